// Progress figures: a goal holds only where the scenario says (lane reached with
// the heading settled, wholly past a vehicle, a point reached), and a run's
// distance and standing time come from its states.
#include "gpgstack/simulation/progress.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gpgstack::simulation {
namespace {

scenario::Scenario merging() {
  return scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) +
                                 "/scenarios/merging.exact.yaml");
}

TEST(Progress, TheMergingSceneGivesRedTheLowerLane) {
  const scenario::Scenario s = merging();
  ASSERT_EQ(s.goals.size(), 1u);
  EXPECT_EQ(s.goals[0].vehicle, s.game.vehicle_index("red"));
  EXPECT_EQ(s.goals[0].type, scenario::Goal::Type::Lane);
  EXPECT_EQ(s.goals[0].lane_y, 0.0);
}

TEST(Progress, ALaneGoalNeedsTheLaneAndASettledHeading) {
  const scenario::Scenario s = merging();
  const scenario::Goal& g = s.goals[0];
  std::vector<Eigen::Vector4d> x = s.initial_states;
  EXPECT_FALSE(goal_holds(s, g, x));  // red starts in the upper lane
  x[0] = {50.0, 0.3, 0.05, 5.0};
  EXPECT_TRUE(goal_holds(s, g, x));
  x[0] = {50.0, 0.3, 0.3, 5.0};  // still turning
  EXPECT_FALSE(goal_holds(s, g, x));
  x[0] = {50.0, 0.3, 0.05 + 2 * M_PI, 5.0};  // headings wrap
  EXPECT_TRUE(goal_holds(s, g, x));
  x[0] = {50.0, 0.8, 0.0, 5.0};  // beside the lane
  EXPECT_FALSE(goal_holds(s, g, x));
}

TEST(Progress, APassGoalNeedsTheCarWhollyAheadAndInALane) {
  const scenario::Scenario s = merging();
  scenario::Goal g{};
  g.vehicle = 0;
  g.type = scenario::Goal::Type::Pass;
  g.other = s.game.vehicle_index("white");  // at x = 45, 4 m long
  std::vector<Eigen::Vector4d> x = s.initial_states;
  x[0] = {50.0, 0.0, 0.0, 5.0};  // rear at 48, white's front at 47
  EXPECT_TRUE(goal_holds(s, g, x));
  x[0] = {48.5, 0.0, 0.0, 5.0};  // rear at 46.5: beside it still
  EXPECT_FALSE(goal_holds(s, g, x));
  x[0] = {50.0, 1.5, 0.0, 5.0};  // between the lanes
  EXPECT_FALSE(goal_holds(s, g, x));
  g.type = scenario::Goal::Type::Reach;
  g.x = 49.0;
  EXPECT_TRUE(goal_holds(s, g, x));
  g.x = 51.0;
  EXPECT_FALSE(goal_holds(s, g, x));
}

TEST(Progress, DistanceStandingTimeAndTheStepOfCompletion) {
  const scenario::Scenario s = merging();
  std::vector<std::vector<Eigen::Vector4d>> states;
  std::vector<Eigen::Vector4d> x = s.initial_states;
  // Red drives 1 m per step down to the lower lane, then stands for three steps.
  for (int t = 0; t < 4; ++t) {
    x[0] = {3.0 + t, 3.0 - t, 0.0, 5.0};
    states.push_back(x);
  }
  for (int t = 0; t < 3; ++t) {
    x[0] = {6.0, 0.0, 0.0, 0.1};
    states.push_back(x);
  }
  const std::vector<CarProgress> p = measure_progress(s, {0}, states);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].has_goal);
  EXPECT_TRUE(p[0].completed);
  EXPECT_EQ(p[0].completed_step, 3);
  EXPECT_NEAR(p[0].distance, 3 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p[0].slow_seconds, 3 * s.game.ts, 1e-12);
  // A car without a goal: figures, no verdict.
  const std::vector<CarProgress> yellow = measure_progress(s, {1}, states);
  EXPECT_FALSE(yellow[0].has_goal);
  EXPECT_FALSE(yellow[0].completed);
}

}  // namespace
}  // namespace gpgstack::simulation
