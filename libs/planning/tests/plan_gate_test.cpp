// PlanGate on the merging scene with the exact model: a plan that passes is
// applied; from a state where any plan brings red closer to blue than it is, the
// new plans fail the check and red falls back, step after step, to its last
// applied plan shifted by the plan's age (its stage `age`) or to full braking,
// while the age grows to the horizon; from then on only braking is left. Every
// refusal is counted.
#include "gpgstack/planning/plan_gate.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

namespace gpgstack::planning {
namespace {

TEST(PlanGate, FallsBackToWhateverKeepsThePairsFartherApart) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  GpgPlannerOptions options;
  options.solver = solver::with_limit_mode(s.solver, solver::LimitMode::Deterministic);
  GpgPlanner planner(s.game, s.game.parameter_values(), options);
  PlanGateOptions gate_options;
  gate_options.check.margin = s.game.collision.margin;
  PlanGate gate(s.game, 0, gate_options);  // red

  planner.plan(s.initial_states);
  const PlanGateDecision first = gate.decide(planner, s.initial_states);
  const solver::Vec applied = planner.solution().x;
  ASSERT_EQ(first.outcome, PlanOutcome::Applied);
  EXPECT_TRUE(first.check.passed);
  EXPECT_EQ(first.input, planner.first_input(0));

  // Red 1 m behind blue in blue's lane, 10 m/s faster: even full braking closes
  // the gap, so no plan can keep the pair as far apart as it is.
  std::vector<Eigen::Vector4d> doomed = s.initial_states;
  doomed[2] = {20.0, 0.0, 0.0, 5.0};
  doomed[0] = {15.0, 0.0, 0.0, 15.0};
  for (int age = 1; age <= s.game.horizon; ++age) {
    planner.plan(doomed);
    const PlanGateDecision& d = gate.decide(planner, doomed);
    SCOPED_TRACE(age);
    EXPECT_EQ(d.fallback_age, age);
    EXPECT_FALSE(d.check.passed);
    if (d.outcome == PlanOutcome::Shifted) {
      ASSERT_LT(age, s.game.horizon);
      // Stage `age` of the applied plan (red's inputs are the first of u).
      EXPECT_EQ(d.input[0], applied[2 * age]);
      EXPECT_EQ(d.input[1], applied[2 * age + 1]);
    } else {
      ASSERT_EQ(d.outcome, PlanOutcome::SafeStop);
      EXPECT_EQ(d.input[0], s.game.vehicles[0].input_lower[0]);  // full braking
    }
  }
  const PlanGateCounts& c = gate.counts();
  EXPECT_EQ(c.applied, 1);
  EXPECT_EQ(c.shifted + c.safe_stops, s.game.horizon);
  EXPECT_GE(c.safe_stops, 1);  // at least at the horizon
  EXPECT_EQ(c.failed_check + c.failed_status, s.game.horizon);
}

TEST(PlanGate, RefusesAVehicleThatDoesNotDecide) {
  const scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  EXPECT_THROW(PlanGate(s.game, 2), std::invalid_argument);  // blue, an obstacle
}

}  // namespace
}  // namespace gpgstack::planning
