// GpgPlanner's warm start across missed steps: a previous plan a horizon old or
// more is dropped (the solve is the same as a fresh planner's), a younger one is
// shifted and used.
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

namespace gpgstack::planning {
namespace {

class GpgPlannerTest : public ::testing::Test {
 protected:
  scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  GpgPlanner make() const {
    return GpgPlanner(s.game, s.game.parameter_values(), {.solver = s.solver});
  }
  std::vector<Eigen::Vector4d> later(int steps) const {
    std::vector<Eigen::Vector4d> states = s.initial_states;
    for (auto& x : states) x[0] += 0.9 * steps;  // everyone moved on at about 4.5 m/s
    return states;
  }
};

TEST_F(GpgPlannerTest, APlanAHorizonOldIsDroppedAndTheSolveStartsAfresh) {
  GpgPlanner planner = make();
  planner.plan(s.initial_states);
  const int horizon = s.game.horizon;
  const std::vector<Eigen::Vector4d> now = later(horizon + 5);
  planner.plan(now, horizon + 5);
  GpgPlanner fresh = make();
  fresh.plan(now);
  EXPECT_EQ(planner.solution().x, fresh.solution().x);
  EXPECT_EQ(planner.stats().inner.iterations, fresh.stats().inner.iterations);
}

TEST_F(GpgPlannerTest, AYoungerPlanIsShiftedAndWarmStartsTheSolve) {
  GpgPlanner planner = make();
  planner.plan(s.initial_states);
  const std::vector<Eigen::Vector4d> now = later(3);
  planner.plan(now, 3);
  GpgPlanner fresh = make();
  fresh.plan(now);
  EXPECT_NE(planner.solution().x, fresh.solution().x);  // it started elsewhere
  EXPECT_NEAR((planner.solution().x - fresh.solution().x).lpNorm<Eigen::Infinity>(), 0.0, 0.5)
      << "both solve the same game";
}

}  // namespace
}  // namespace gpgstack::planning
