#include "gpgstack/simulation/closed_loop.hpp"

#include <gtest/gtest.h>

namespace gpgstack::simulation {
namespace {

game::Scenario merging() {
  return game::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
}

TEST(ClosedLoop, CorrectCourteousBeliefMergesWithoutViolation) {
  const game::Scenario s = merging();
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  const RunResult r = run_closed_loop(s, {"courteous", "courteous", false}, options, nullptr);
  ASSERT_EQ(r.steps.size(), 55u);
  // Red ends in the right lane (y ≈ 0), ahead of yellow, behind blue.
  const auto& last = r.steps.back().states;
  EXPECT_LT(std::abs(last[0][1]), 0.5);
  EXPECT_GT(last[0][0], last[1][0]);
  EXPECT_LT(last[0][0], last[2][0]);
  EXPECT_LT(r.max_violation, 1e-2);
}

TEST(ClosedLoop, UnknownBehaviourIsRejected) {
  const game::Scenario s = merging();
  EXPECT_THROW(run_closed_loop(s, {"reckless", "courteous", false}, {}, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::simulation
