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
  const RunResult r = run_closed_loop(s, {"courteous", "courteous", false}, options, {});
  ASSERT_EQ(r.steps.size(), 55u);
  // Red ends in the right lane (y ≈ 0), ahead of yellow, behind blue.
  const auto& last = r.steps.back().states;
  EXPECT_LT(std::abs(last[0][1]), 0.5);
  EXPECT_GT(last[0][0], last[1][0]);
  EXPECT_LT(last[0][0], last[2][0]);
  EXPECT_LT(r.max_violation, 1e-2);
}

// The paper's result pattern (Table: closed-loop potential and violation), in
// deterministic mode: the solves that the paper's 0.1 s wall-clock cap stops
// (the colliding run's GPG, the learning updates) stop on the scenario's
// evaluation limits instead, so the result does not depend on the machine.
TEST(ClosedLoop, ReproducesThePapersPattern) {
  const scenario::Scenario s = with_limit_mode(merging(), solver::LimitMode::Deterministic);
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  auto run = [&](const std::string& human, const std::string& belief, bool learning) {
    OnlineBeliefLearner learner(s);
    const RunResult r = run_closed_loop(s, {human, belief, learning}, options, {&learner});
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

// Two deterministic runs of every merging case (human × belief × fixed or learning)
// give the same trajectories bit for bit, also the runs whose solves stop on a
// limit: the stubborn human with a courteous belief and a fixed belief (the GPG hits
// its limit at many steps; under the time cap this run gave potentials from 79 to
// 382) and the wrong-belief learning runs (the learner hits its limit).
TEST(ClosedLoop, DeterministicRunsOfEveryCaseAreBitIdentical) {
  const scenario::Scenario s = with_limit_mode(merging(), solver::LimitMode::Deterministic);
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  int limit_hits = 0;
  for (const bool learning : {false, true})
    for (const char* human : {"courteous", "stubborn"})
      for (const char* belief : {"courteous", "stubborn"}) {
        const RunCase run{human, belief, learning};
        OnlineBeliefLearner learner_a(s), learner_b(s);
        const RunResult a = run_closed_loop(s, run, options, {&learner_a});
        const RunResult b = run_closed_loop(s, run, options, {&learner_b});
        ASSERT_EQ(a.steps.size(), b.steps.size());
        int hits = 0;
        for (std::size_t t = 0; t < a.steps.size(); ++t) {
          const StepRecord& x = a.steps[t];
          const StepRecord& y = b.steps[t];
          ASSERT_EQ(x.states.size(), y.states.size());
          for (std::size_t v = 0; v < x.states.size(); ++v) {
            ASSERT_TRUE(x.states[v] == y.states[v])
                << run.label() << " step " << t << " vehicle " << v;
            ASSERT_TRUE(x.inputs[v] == y.inputs[v])
                << run.label() << " step " << t << " vehicle " << v;
          }
          ASSERT_EQ(x.beliefs, y.beliefs) << run.label() << " step " << t;
          for (std::size_t p = 0; p < x.solves.size(); ++p) {
            ASSERT_EQ(x.solves[p].inner, y.solves[p].inner) << run.label() << " step " << t;
            hits += x.solves[p].status == solver::SolverStatus::EvaluationLimit;
          }
          ASSERT_EQ(x.learning_stats.size(), y.learning_stats.size());
          for (std::size_t c = 0; c < x.learning_stats.size(); ++c) {
            ASSERT_EQ(x.learning_stats[c].inner, y.learning_stats[c].inner)
                << run.label() << " step " << t;
            hits += x.learning_stats[c].status == solver::SolverStatus::EvaluationLimit;
          }
        }
        EXPECT_EQ(a.potential_shared_per_player, b.potential_shared_per_player);
        std::printf("[run] %-40s potential %9.4f, %d solves stopped on the evaluation limit\n",
                    run.label().c_str(), a.potential_shared_per_player, hits);
        limit_hits += hits;
      }
  // The cases exercise the limit (else they would prove nothing about it).
  EXPECT_GT(limit_hits, 0);
}

// The merging scene's learner (Gauss–Newton direction with Levenberg–Marquardt
// damping, multipliers of inactive constraints pinned) settles every update of the
// four learning runs well inside its evaluation cap. With the paper's L-BFGS and
// every multiplier free, the wrong-belief runs hit the cap in 6 and 1 updates.
// Evaluation counts are the same on every machine (deterministic mode).
TEST(ClosedLoop, LearningUpdatesSettleWellInsideTheirCap) {
  const scenario::Scenario s = with_limit_mode(merging(), solver::LimitMode::Deterministic);
  ASSERT_TRUE(s.learning);
  const int cap = s.learning->solver.max_evaluations;
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  for (const char* human : {"courteous", "stubborn"})
    for (const char* belief : {"courteous", "stubborn"}) {
      OnlineBeliefLearner learner(s);
      const RunResult r = run_closed_loop(s, {human, belief, true}, options, {&learner});
      int most = 0;
      for (const StepRecord& step : r.steps) {
        ASSERT_EQ(step.learning_stats.size(), 1u);
        const solver::AlmStats& update = step.learning_stats[0];
        EXPECT_EQ(update.status, solver::SolverStatus::Converged)
            << r.run.label() << " step " << step.step;
        most = std::max(most, update.inner.evaluations());
      }
      std::printf("[run] %-40s most evaluations of an update %d (cap %d)\n", r.run.label().c_str(),
                  most, cap);
      EXPECT_LE(most, cap / 4) << r.run.label();
      EXPECT_LE(r.max_violation, 1e-2) << r.run.label();
    }
}

TEST(ClosedLoop, UnknownBehaviourIsRejected) {
  const scenario::Scenario s = merging();
  EXPECT_THROW(run_closed_loop(s, {"reckless", "courteous", false}, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::simulation
