// Closed loops with the exact collision model and checked plans (car::Car), on
// the merging scene and on scenes of our own (overtaking a slow car, crossing two
// lanes past a car, merging with two humans): no two vehicles come closer than
// the 0.3 m margin, at the steps or between them (measured at 8 sub-steps by the
// exact signed distance), and every plan the autonomous car applied passed the
// independent check. The paper's product form on the same merging run lets red
// and blue overlap. Two learning runs that collided while unconverged learner
// updates were applied keep the margin with the scenes' apply_unconverged: false.
#include "gpgstack/game/separation.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace gpgstack::simulation {
namespace {

scenario::Scenario scene(const std::string& file) {
  return with_limit_mode(
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/" + file),
      solver::LimitMode::Deterministic);
}

RunResult run(const scenario::Scenario& s, const RunCase& c) {
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  OnlineBeliefLearner learner(s);
  RunResult r = run_closed_loop(s, c, options, {&learner});
  int applied = 0, fallbacks = 0;
  for (const auto& g : r.gate_counts) {
    applied += g.applied;
    fallbacks += g.shifted + g.safe_stops;
  }
  std::printf("[run] %-12s %-40s min distance %.3f m, plans applied %d, fallbacks %d\n",
              s.name.c_str(), c.label().c_str(), r.min_distance, applied, fallbacks);
  return r;
}

void expect_margin_kept(const scenario::Scenario& s, const RunResult& r) {
  EXPECT_EQ(car::default_acceptance(s.game), car::PlanAcceptance::Checked);
  EXPECT_GE(r.min_distance, s.game.collision.margin)
      << "closest pair " << r.closest_pair[0] << "-" << r.closest_pair[1] << " at step "
      << r.closest_step;
  // Independently of the run's own measure: the exact distance of every pair of
  // which one vehicle decides, at the states of every step.
  const game::GameDefinition& def = s.game;
  for (const StepRecord& step : r.steps)
    for (const auto& [a, b] : def.pairs_with_a_player()) {
      const auto& xa = step.states[static_cast<std::size_t>(a)];
      const auto& xb = step.states[static_cast<std::size_t>(b)];
      EXPECT_GE(game::signed_distance(game::corners(xa[0], xa[1], xa[2], def.vehicles[a].shape),
                                      game::corners(xb[0], xb[1], xb[2], def.vehicles[b].shape)),
                def.collision.margin)
          << "step " << step.step << ", vehicles " << a << "-" << b;
    }
}

TEST(ExactCollision, MergingKeepsTheMarginWhereThePapersModelOverlaps) {
  const scenario::Scenario exact = scene("merging.exact.yaml");
  for (const RunCase& c :
       {RunCase{"courteous", "courteous", false}, RunCase{"stubborn", "stubborn", false},
        RunCase{"stubborn", "courteous", true}}) {
    SCOPED_TRACE(c.label());
    const RunResult r = run(exact, c);
    expect_margin_kept(exact, r);
    EXPECT_GT(r.gate_counts.front().applied, 0);
  }
  // The paper's model, stubborn human and courteous belief: red drives into blue
  // (overlaps of 0.79 m with L-BFGS, 0.45 m with the Gauss–Newton direction).
  const scenario::Scenario paper = scene("merging.yaml");
  const RunResult p = run(paper, {"stubborn", "courteous", false});
  EXPECT_LT(p.min_distance, -0.3);
}

// Safe and moving: with the side guide red completes the merge (in the lower
// lane, heading settled) with a correct belief and with learning from a wrong
// one, as the paper's model does. Without it red stopped behind the white car,
// half way between the lanes, in every run (the separators kept the side of the
// first prediction: red above yellow).
TEST(ExactCollision, MergingCompletesTheMergeAndKeepsTheMargin) {
  const scenario::Scenario exact = scene("merging.exact.yaml");
  for (const RunCase& c :
       {RunCase{"courteous", "courteous", false}, RunCase{"courteous", "stubborn", true}}) {
    SCOPED_TRACE(c.label());
    const RunResult r = run(exact, c);
    expect_margin_kept(exact, r);
    const std::vector<CarProgress> p = measure_progress(exact, r);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_TRUE(p[0].completed) << "red ends at x " << p[0].final_state[0] << ", y "
                                << p[0].final_state[1];
    EXPECT_LT(p[0].completed_step, 45);
    EXPECT_EQ(p[0].slow_seconds, 0.0);
    EXPECT_GT(p[0].distance, 50.0);
  }
}

// Two autonomous cars, each solving the game with the other's shared parameters:
// both merge. While the braking tail steered back to the lane heading at once,
// red's merging plans failed it against the white car (from step 29), red braked
// to a stop half way between the lanes, and in the stubborn-human run yellow drove
// 0.90 m into it; braking along the plan's path (PathStop), every plan passes.
TEST(ExactCollision, TwoAutonomousCarsBothMergeAndKeepTheMargin) {
  const scenario::Scenario s = scene("merging-two-autonomous.yaml");
  const RunResult r = run(s, {"stubborn", "stubborn", false});
  expect_margin_kept(s, r);
  const std::vector<CarProgress> p = measure_progress(s, r);
  ASSERT_EQ(p.size(), 2u);
  for (const CarProgress& car : p) {
    EXPECT_TRUE(car.completed) << "vehicle " << car.vehicle << " ends at x " << car.final_state[0]
                               << ", y " << car.final_state[1];
    EXPECT_EQ(car.slow_seconds, 0.0);
  }
  for (const auto& g : r.gate_counts) EXPECT_EQ(g.failed_check, 0);
}

TEST(ExactCollision, OvertakingASlowCarKeepsTheMargin) {
  const scenario::Scenario s = scene("overtaking.yaml");
  const RunResult r = run(s, {"courteous", "courteous", false});
  expect_margin_kept(s, r);
  // Red ends ahead of the slow car, back in its lane.
  const auto& last = r.steps.back().states;
  EXPECT_GT(last[0][0], last[1][0] + 4.0);
  EXPECT_LT(std::abs(last[0][1]), 1.0);
  EXPECT_TRUE(measure_progress(s, r).front().completed);
}

TEST(ExactCollision, CrossingTwoLanesPastACarKeepsTheMargin) {
  const scenario::Scenario s = scene("crossing.yaml");
  const RunResult r = run(s, {"courteous", "courteous", false});
  expect_margin_kept(s, r);
  // Red leaves the right lane for the left ones, past blue.
  const auto& last = r.steps.back().states;
  EXPECT_GT(last[0][1], 3.5);
  EXPECT_GT(last[0][0], last[1][0]);
  // And settles in the left lane (without the side guide it ended between the
  // middle and left lanes, y = 4.5).
  EXPECT_TRUE(measure_progress(s, r).front().completed);
}

TEST(ExactCollision, LearningRunsThatCollidedWithUnsettledEstimatesKeepTheMargin) {
  const scenario::Scenario crossing = scene("crossing.yaml");
  ASSERT_FALSE(crossing.learning->apply_unconverged);
  expect_margin_kept(crossing, run(crossing, {"stubborn", "stubborn", true}));
  const scenario::Scenario two = scene("merging-two-humans.yaml");
  expect_margin_kept(two, run(two, {"courteous", "stubborn", true}));
}

}  // namespace
}  // namespace gpgstack::simulation
