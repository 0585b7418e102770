// The closed loop taken apart as the services run it: the traffic simulation
// (humans and obstacles), the autonomous car's planner and the learner's shadow,
// each on its own, exchanging only states and applied inputs. It must give the
// one-process closed loop's trajectory, potential and violation bit for bit.
#include "gpgstack/simulation/traffic_simulation.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/shadow_belief_learner.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace gpgstack::simulation {
namespace {

scenario::Scenario merging() {
  return with_limit_mode(scenario::load_scenario(scenario::testing::merging_path()),
                         solver::LimitMode::Deterministic);
}

struct Decomposed {
  std::vector<std::vector<Eigen::Vector4d>> states;  // x_t per step
  TrafficTotals totals;
};

Decomposed run_decomposed(const scenario::Scenario& s, const RunCase& run) {
  planning::GpgPlannerOptions options;
  options.solver = s.solver;
  TrafficSimulation sim(s, run.human_behaviour, {options});
  const int car = sim.autonomous_vehicles().front();
  int car_player = 0;
  while (s.game.players[car_player] != car) ++car_player;
  planning::GpgPlanner planner(s.game, s.with_human_behaviour(run.belief), options);
  std::unique_ptr<ShadowBeliefLearner> learner;
  if (run.learning)
    learner =
        std::make_unique<ShadowBeliefLearner>(s, car, s.with_human_behaviour(run.belief), options);
  Decomposed out;
  while (!sim.finished()) {
    out.states.push_back(sim.states());
    if (learner) {
      if (learner->has_pending()) {
        const ShadowBeliefLearner::Update& u = learner->learn(sim.last_inputs());
        // Kept only where the learner itself kept θ̂ (an unconverged update).
        EXPECT_TRUE(u.accepted || u.learner.kept) << u.rejected;
        planner.set_parameters(learner->theta());
      }
      learner->shadow_solve(sim.states());
    }
    planner.plan(sim.states());
    sim.plan_humans();
    sim.advance({planner.first_input(car_player)});
  }
  out.totals = sim.totals();
  return out;
}

void expect_same_as_closed_loop(const RunCase& run) {
  const scenario::Scenario s = merging();
  ClosedLoopOptions options;
  options.planner.solver = s.solver;
  OnlineBeliefLearner learner(s);
  const RunResult reference = run_closed_loop(s, run, options, {&learner});
  const Decomposed decomposed = run_decomposed(s, run);
  ASSERT_EQ(decomposed.states.size(), reference.steps.size());
  for (std::size_t t = 0; t < reference.steps.size(); ++t)
    for (std::size_t v = 0; v < reference.steps[t].states.size(); ++v)
      ASSERT_EQ(decomposed.states[t][v], reference.steps[t].states[v])
          << run.label() << ": step " << t << ", vehicle " << v;
  EXPECT_EQ(decomposed.totals.potential_shared_per_player, reference.potential_shared_per_player);
  EXPECT_EQ(decomposed.totals.potential_shared_once, reference.potential_shared_once);
  EXPECT_EQ(decomposed.totals.max_violation, reference.max_violation);
}

TEST(TrafficSimulation, WithAFixedBeliefGivesTheClosedLoopBitForBit) {
  expect_same_as_closed_loop({"stubborn", "courteous", false});
}

TEST(TrafficSimulation, WithTheShadowLearnerGivesTheLearningClosedLoopBitForBit) {
  expect_same_as_closed_loop({"courteous", "stubborn", true});
}

TEST(TrafficSimulation, RefusesMisuse) {
  const scenario::Scenario s = merging();
  EXPECT_THROW(TrafficSimulation(s, "reckless", {}), std::invalid_argument);
  TrafficSimulation sim(s, "courteous", {});
  EXPECT_THROW(sim.advance({Eigen::Vector2d::Zero()}), std::logic_error);  // humans not planned
  sim.plan_humans();
  EXPECT_THROW(sim.advance({}), std::invalid_argument);
  EXPECT_THROW(sim.advance({Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0)}),
               std::invalid_argument);
  EXPECT_NO_THROW(sim.advance({Eigen::Vector2d::Zero()}));
  EXPECT_EQ(sim.step_index(), 1);
}

TEST(ShadowBeliefLearner, RefusesAVehicleThatIsNotAnAutonomousPlayer) {
  const scenario::Scenario s = merging();
  EXPECT_THROW(ShadowBeliefLearner(s, 1, s.game.parameter_values(), {}), std::invalid_argument);
  EXPECT_THROW(ShadowBeliefLearner(s, 99, s.game.parameter_values(), {}), std::invalid_argument);
  ShadowBeliefLearner learner(s, 0, s.game.parameter_values(), {});
  EXPECT_THROW(learner.learn({}), std::logic_error);
}

TEST(ShadowBeliefLearner, AnUpdateItsLearnerThrowsAwayIsNotAccepted) {
  // Before, an update that hit its cap and was thrown away (apply_unconverged
  // false) was reported accepted: the learner service's updates_kept_previous
  // stayed 0 in a run where 28 updates were thrown away.
  scenario::Scenario s = merging();
  s.learning->apply_unconverged = false;
  s.learning->solver.max_evaluations = 1;
  planning::GpgPlannerOptions planner;
  planner.solver = s.solver;
  ShadowBeliefLearner learner(s, 0, s.game.parameter_values(), planner);
  const std::vector<double> before = learner.theta();
  const std::vector<Eigen::Vector2d> zero(s.initial_states.size(), Eigen::Vector2d::Zero());
  bool updated = false;
  for (int i = 0; i <= s.learning->problem.observations && !updated; ++i) {
    learner.shadow_solve(s.initial_states);
    const ShadowBeliefLearner::Update& u = learner.learn(zero);
    if (!u.learner.updated) {
      EXPECT_TRUE(u.accepted);  // no update yet: nothing to keep or refuse
      continue;
    }
    updated = true;
    EXPECT_TRUE(u.learner.kept);
    EXPECT_FALSE(u.accepted);
    EXPECT_NE(u.rejected.find("did not converge"), std::string::npos) << u.rejected;
    EXPECT_EQ(learner.theta(), before);
  }
  EXPECT_TRUE(updated);
}

}  // namespace
}  // namespace gpgstack::simulation
