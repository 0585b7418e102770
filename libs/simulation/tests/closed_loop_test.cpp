#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"

#include <cstdio>

#include <gtest/gtest.h>

namespace gpgstack::simulation {
namespace {

scenario::Scenario merging() {
  return scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
}

TEST(ClosedLoop, CorrectCourteousBeliefMergesWithoutViolation) {
  const scenario::Scenario s = merging();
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

// The paper's result pattern (Table: closed-loop potential and violation). The
// learning runs stop their updates on a 0.1 s wall-clock limit, as the paper's do;
// the checks leave room for a slower machine.
TEST(ClosedLoop, ReproducesThePapersPattern) {
  const scenario::Scenario s = merging();
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  auto run = [&](const std::string& human, const std::string& belief, bool learning) {
    OnlineBeliefLearner learner(s);
    const RunResult r = run_closed_loop(s, {human, belief, learning}, options, &learner);
    std::printf("[run] %-40s potential %9.4f (shared once %9.4f)  max violation %.3e\n",
                r.run.label().c_str(), r.potential_shared_per_player, r.potential_shared_once,
                r.max_violation);
    return r;
  };
  const RunResult cc = run("courteous", "courteous", false);
  const RunResult ss = run("stubborn", "stubborn", false);
  const RunResult cs = run("courteous", "stubborn", false);
  const RunResult sc = run("stubborn", "courteous", false);
  const RunResult cs_learn = run("courteous", "stubborn", true);
  const RunResult sc_learn = run("stubborn", "courteous", true);
  // Correct beliefs: within 10% of the paper's 36.1758 and 44.1246.
  EXPECT_NEAR(cc.potential_shared_per_player, 36.1758, 3.6);
  EXPECT_NEAR(ss.potential_shared_per_player, 44.1246, 4.4);
  // Wrong beliefs without learning: suboptimal, or colliding.
  EXPECT_GT(cs.potential_shared_per_player, 1.5 * cc.potential_shared_per_player);
  EXPECT_GT(sc.max_violation, 1.0);
  // With learning: as good as the correct belief, and safe.
  EXPECT_NEAR(cs_learn.potential_shared_per_player, cc.potential_shared_per_player,
              0.1 * cc.potential_shared_per_player);
  EXPECT_NEAR(sc_learn.potential_shared_per_player, ss.potential_shared_per_player,
              0.1 * ss.potential_shared_per_player);
  EXPECT_LE(cs_learn.max_violation, 1e-2);
  EXPECT_LE(sc_learn.max_violation, 1e-2);
}

TEST(ClosedLoop, UnknownBehaviourIsRejected) {
  const scenario::Scenario s = merging();
  EXPECT_THROW(run_closed_loop(s, {"reckless", "courteous", false}, {}, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::simulation
