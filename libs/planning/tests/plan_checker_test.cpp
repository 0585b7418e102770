// The independent plan check on the merging scene's vehicles, placed by hand: a
// head-on plan fails where and when the cars meet, adjacent lanes pass with the
// distance between the sides, and a car crossing another between two samples is
// found only at the sub-steps; the braking tail sees a plan that leaves no room
// to stop short of an obstacle ahead, and only ahead.
#include "gpgstack/planning/plan_checker.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "malloc_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpgstack::planning {
namespace {

class PlanCheckerTest : public ::testing::Test {
 protected:
  scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  game::GameLayout layout{s.game};
  solver::Vec u = solver::Vec::Zero(layout.dims.n);  // every player keeps its speed
  std::vector<Eigen::Vector2d> held =
      std::vector<Eigen::Vector2d>(s.game.vehicles.size(), Eigen::Vector2d::Zero());
  /// red (0) and yellow (1) where given, the obstacles far away.
  std::vector<Eigen::Vector4d> states(const Eigen::Vector4d& red, const Eigen::Vector4d& yellow) {
    std::vector<Eigen::Vector4d> x = s.initial_states;
    x[0] = red;
    x[1] = yellow;
    for (std::size_t v = 2; v < x.size(); ++v) x[v] = {1000.0 + 50.0 * v, 0, 0, 0};
    return x;
  }
};

TEST_F(PlanCheckerTest, AHeadOnPlanFailsWhereAndWhenTheCarsMeet) {
  PlanChecker check(s.game, {.margin = 0.3});
  // 6 m between the bumpers, closing at 10 m/s: they touch at 0.6 s.
  const PlanCheckResult& r = check.check(layout, states({10, 0, M_PI, 5}, {0, 0, 0, 5}), held, u);
  EXPECT_FALSE(r.passed);
  EXPECT_LT(r.min_distance, -1.0);
  EXPECT_EQ(r.vehicle_a, 0);
  EXPECT_EQ(r.vehicle_b, 1);
  EXPECT_GT(r.time_s, 0.6);
  // After the present, at 4 points per step, 5 pairs (blue and white are both
  // obstacles: nobody's to move).
  EXPECT_EQ(r.points_checked, s.game.horizon * 4 * 5);
}

TEST_F(PlanCheckerTest, AdjacentLanesPassWithTheDistanceBetweenTheSides) {
  PlanChecker check(s.game, {.margin = 0.3});
  const PlanCheckResult& r = check.check(layout, states({0, 3.5, 0, 5}, {0, 0, 0, 5}), held, u);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(r.min_distance, 1.5, 1e-9);
  // 2.5 m apart and drifting 0.25 m/s closer: 1.75 m after 3 s, inside a 2 m margin.
  const auto drifting = states({0, 4.5, -0.05, 5}, {0, 0, 0, 5});
  EXPECT_TRUE(check.check(layout, drifting, held, u).passed);
  PlanChecker strict(s.game, {.margin = 2.0});
  EXPECT_FALSE(strict.check(layout, drifting, held, u).passed);
}

TEST_F(PlanCheckerTest, ACrossingBetweenTwoSamplesIsFoundAtTheSubSteps) {
  // Red at 50 m/s jumps 10 m per step: from 1.5 m behind yellow (standing) to
  // 0.5 m past it, through it, with no sample inside.
  const auto x = states({-5.5, 0, 0, 50}, {0, 0, 0, 0});
  PlanChecker samples_only(s.game, {.margin = 0.3, .substeps = 1});
  const PlanCheckResult& coarse = samples_only.check(layout, x, held, u);
  EXPECT_TRUE(coarse.passed) << coarse.min_distance;
  PlanChecker sub_steps(s.game, {.margin = 0.3, .substeps = 4});
  const PlanCheckResult& fine = sub_steps.check(layout, x, held, u);
  EXPECT_FALSE(fine.passed);
  EXPECT_LT(fine.min_distance, -1.0);
  EXPECT_NEAR(fine.time_s, 0.1, 1e-9);  // half a step in
}

TEST_F(PlanCheckerTest, APairAlreadyTooCloseMustOnlyNotComeCloser) {
  PlanChecker check(s.game, {.margin = 0.3});
  // Side by side 0.1 m apart, both at 5 m/s: it stays 0.1 m, which passes.
  const PlanCheckResult& same = check.check(layout, states({0, 2.1, 0, 5}, {0, 0, 0, 5}), held, u);
  EXPECT_TRUE(same.passed) << same.min_distance;
  EXPECT_NEAR(same.min_distance, 0.1, 1e-9);
  // Red drifting towards yellow: it comes closer than it is, which fails.
  const PlanCheckResult& closing =
      check.check(layout, states({0, 2.1, -0.01, 5}, {0, 0, 0, 5}), held, u);
  EXPECT_FALSE(closing.passed);
}

TEST_F(PlanCheckerTest, TheBrakingTailNeedsRoomToStopShortOfAnObstacleAhead) {
  // Red at 10 m/s in white's lane, its front 36 m behind white (standing), keeping
  // its speed: 6 m short of white after the 3 s horizon, which passes; braking at
  // 2 m/s² takes another 25 m.
  std::vector<Eigen::Vector4d> x = states({5, 3, 0, 10}, {0, -20, 0, 0});
  x[3] = s.initial_states[3];  // white
  PlanChecker check(s.game, {.margin = 0.3});
  const PlanCheckResult& horizon = check.check(layout, x, held, u);
  EXPECT_TRUE(horizon.passed);
  EXPECT_NEAR(horizon.min_distance, 6.0, 1e-9);
  EXPECT_FALSE(horizon.while_braking);
  // Braking after 1 s (10 m) stops 1 m short of white; after 2 s it cannot.
  const PlanCheckResult& early = check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 5});
  EXPECT_TRUE(early.passed) << early.min_distance;
  EXPECT_NEAR(early.min_distance, 1.0, 0.05);
  EXPECT_TRUE(early.while_braking);
  const PlanCheckResult& late = check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 10});
  EXPECT_FALSE(late.passed);
  EXPECT_LT(late.min_distance, -1.0);
  EXPECT_EQ(late.vehicle_a, 0);
  EXPECT_EQ(late.vehicle_b, 3);
  EXPECT_TRUE(late.while_braking);
  EXPECT_GT(late.time_s, 3.0);  // past the horizon: the horizon alone passed it
  EXPECT_FALSE(check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 15}).passed);
}

TEST_F(PlanCheckerTest, TheBrakingTailIgnoresObstaclesBehind) {
  // Blue at 5 m/s, 1 m behind red in its lane: red braking in front of it is
  // blue's driver's to see, not a fault of red's plan.
  std::vector<Eigen::Vector4d> x = states({10, 0, 0, 5}, {0, -20, 0, 0});
  x[2] = {5, 0, 0, 5};  // blue's front 1 m behind red's rear
  PlanChecker check(s.game, {.margin = 0.3});
  const PlanCheckResult& r = check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 0});
  EXPECT_TRUE(r.passed) << r.min_distance << " at " << r.time_s;
  EXPECT_NEAR(r.min_distance, 1.0, 1e-9);
}

TEST_F(PlanCheckerTest, ACheckAllocatesNothingAfterTheFirst) {
  PlanChecker check(s.game);
  const auto x = states({0, 3.5, 0, 5}, {0, 0, 0, 5});
  (void)check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 5});
  const long before = gpgstack_allocation_count();
  (void)check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 5});
  (void)check.check(layout, x, held, u);
  EXPECT_EQ(gpgstack_allocation_count() - before, 0);
}

TEST_F(PlanCheckerTest, BadOptionsAndSizesAreRefused) {
  EXPECT_THROW(PlanChecker(s.game, {.margin = -0.1}), std::invalid_argument);
  EXPECT_THROW(PlanChecker(s.game, {.margin = 0.3, .substeps = 0}), std::invalid_argument);
  PlanChecker check(s.game);
  EXPECT_THROW(check.check(layout, {}, held, u), std::invalid_argument);
  EXPECT_THROW(PlanChecker(s.game, {.max_tail_steps = -1}), std::invalid_argument);
  const auto x = states({0, 3.5, 0, 5}, {0, 0, 0, 5});
  EXPECT_THROW(check.check(layout, x, held, u, {.vehicle = 2, .from_stage = 0}),  // blue
               std::invalid_argument);
  EXPECT_THROW(check.check(layout, x, held, u, {.vehicle = 9, .from_stage = 0}),
               std::invalid_argument);
  EXPECT_THROW(check.check(layout, x, held, u, {.vehicle = 0, .from_stage = 16}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::planning
