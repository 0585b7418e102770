// PlanGate on the merging scene with the exact model: a plan that passes is
// applied; from a state where any plan brings red closer to blue than it is, the
// new plans fail the check and red falls back, step after step, to its last
// applied plan shifted by the plan's age (its stage `age`) or to full braking,
// while the age grows to fallback_stages; from then on, and after any braking,
// only braking is left. States not planned from age the plan by their steps.
// Every refusal is counted.
#include "gpgstack/planning/plan_gate.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

namespace gpgstack::planning {
namespace {

/// Red's planner and gate on the exact merging scene, and a state no plan can
/// keep apart: red 1 m behind blue in blue's lane, 10 m/s faster (even full
/// braking closes the gap).
class PlanGateTest : public ::testing::Test {
 protected:
  static GpgPlannerOptions deterministic(const scenario::Scenario& sc) {
    GpgPlannerOptions options;
    options.solver = solver::with_limit_mode(sc.solver, solver::LimitMode::Deterministic);
    return options;
  }
  static std::vector<Eigen::Vector4d> doomed_states(const scenario::Scenario& sc) {
    std::vector<Eigen::Vector4d> x = sc.initial_states;
    x[2] = {20.0, 0.0, 0.0, 5.0};
    x[0] = {15.0, 0.0, 0.0, 15.0};
    return x;
  }
  scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  GpgPlanner planner{s.game, s.game.parameter_values(), deterministic(s)};
  PlanGate gate{s.game, 0, default_gate_options(s.game)};  // red
  std::vector<Eigen::Vector4d> doomed = doomed_states(s);
};

TEST_F(PlanGateTest, FallsBackToWhateverKeepsThePairsFartherApart) {
  planner.plan(s.initial_states);
  const PlanGateDecision first = gate.decide(planner, s.initial_states);
  const solver::Vec applied = planner.solution().x;
  ASSERT_EQ(first.outcome, PlanOutcome::Applied);
  EXPECT_TRUE(first.check.passed);
  EXPECT_EQ(first.input, planner.first_input(0));

  const int stages = s.game.fallback_stages;
  const int steps = stages + 2;
  bool braking = false;
  for (int age = 1; age <= steps; ++age) {
    planner.plan(doomed);
    const PlanGateDecision& d = gate.decide(planner, doomed);
    SCOPED_TRACE(age);
    EXPECT_EQ(d.fallback_age, braking ? stages : std::min(age, stages));
    EXPECT_FALSE(d.check.passed);
    if (d.outcome == PlanOutcome::Shifted) {
      ASSERT_FALSE(braking);  // after braking there is nothing to shift
      ASSERT_LT(age, stages);
      // Stage `age` of the applied plan (red's inputs are the first of u).
      EXPECT_EQ(d.input[0], applied[2 * age]);
      EXPECT_EQ(d.input[1], applied[2 * age + 1]);
    } else {
      ASSERT_EQ(d.outcome, PlanOutcome::SafeStop);
      EXPECT_EQ(d.input[0], s.game.vehicles[0].input_lower[0]);  // full braking
      braking = true;
    }
  }
  const PlanGateCounts& c = gate.counts();
  EXPECT_EQ(c.applied, 1);
  EXPECT_EQ(c.shifted + c.safe_stops, steps);
  EXPECT_GE(c.safe_stops, 3);  // at least from fallback_stages on
  EXPECT_EQ(c.failed_check + c.failed_status, steps);
}

TEST_F(PlanGateTest, StatesNotPlannedFromAgeTheAppliedPlan) {
  planner.plan(s.initial_states);
  ASSERT_EQ(gate.decide(planner, s.initial_states).outcome, PlanOutcome::Applied);
  // A refused plan three steps later (two states lost): the fallback is three
  // stages old, whichever it is; four more and the plan is used up.
  planner.plan(doomed);
  EXPECT_EQ(gate.decide(planner, doomed, 3).fallback_age, 3);
  planner.plan(doomed);
  const PlanGateDecision& used_up = gate.decide(planner, doomed, 4);
  EXPECT_EQ(used_up.fallback_age, s.game.fallback_stages);
  EXPECT_EQ(used_up.outcome, PlanOutcome::SafeStop);
  EXPECT_THROW(gate.decide(planner, doomed, 0), std::invalid_argument);
  // Told that the car brakes (a safe stop sent without a solve): nothing to shift.
  planner.plan(s.initial_states);
  ASSERT_EQ(gate.decide(planner, s.initial_states).outcome, PlanOutcome::Applied);
  gate.forget_applied();
  planner.plan(doomed);
  EXPECT_EQ(gate.decide(planner, doomed).outcome, PlanOutcome::SafeStop);
}

TEST(PlanGate, RefusesAVehicleThatDoesNotDecide) {
  const scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  EXPECT_THROW(PlanGate(s.game, 2), std::invalid_argument);  // blue, an obstacle
}

}  // namespace
}  // namespace gpgstack::planning
