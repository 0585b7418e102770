// A Car on the merging scene with the exact model: a plan that passes the check
// is applied; from a state where any plan brings red closer to blue than it is,
// the new plans fail the check and red falls back, cycle after cycle, to the
// plan it follows shifted on (its stage `age`) or to full braking, while the age
// grows to fallback_stages; from then on, and after any braking, only braking is
// left. Cycles not planned from age the plan by their steps. What it falls back
// to is what it follows, and so what it publishes. Every decision is counted.
#include "gpgstack/car/car.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include "malloc_counter.hpp"

#include <gtest/gtest.h>

namespace gpgstack::car {
namespace {

/// Red's car on the exact merging scene, and a state no plan can keep apart: red
/// 1 m behind blue in blue's lane, 10 m/s faster (even full braking closes the
/// gap).
class CarTest : public ::testing::Test {
 protected:
  static planning::GpgPlannerOptions deterministic(const scenario::Scenario& sc) {
    planning::GpgPlannerOptions options;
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
  Car car{s.game, 0, s.game.parameter_values(), deterministic(s), default_car_options(s.game)};
  std::vector<Eigen::Vector4d> doomed = doomed_states(s);
};

TEST_F(CarTest, FallsBackToWhateverKeepsThePairsFartherApart) {
  ASSERT_EQ(car.options().acceptance, PlanAcceptance::Checked);
  const SolvedPlan& solved = car.solve(s.initial_states, 0, 0);
  ASSERT_TRUE(solved.check.has_value());
  EXPECT_TRUE(solved.check->passed);
  const messages::Plan applied = solved.plan;
  const CarDecision first = car.decide(solved);
  ASSERT_EQ(first.outcome, PlanOutcome::Applied);
  EXPECT_EQ(first.input, car.planner().first_input(0));
  EXPECT_EQ(*first.plan, applied);

  const int stages = s.game.fallback_stages;
  const int steps = stages + 2;
  bool braking = false;
  for (int age = 1; age <= steps; ++age) {
    const SolvedPlan& refused = car.solve(doomed, static_cast<std::uint64_t>(age), age);
    ASSERT_TRUE(refused.check.has_value());
    EXPECT_FALSE(refused.check->passed);
    const CarDecision& d = car.decide(refused);
    SCOPED_TRACE(age);
    EXPECT_EQ(d.refusal, CarDecision::Refusal::Check);
    EXPECT_NE(car.describe_refusal(d, refused).find("independent check"), std::string::npos);
    EXPECT_EQ(d.plan->cycle, static_cast<std::uint64_t>(age));
    EXPECT_EQ(d.plan->fallback_age, static_cast<std::uint32_t>(age));
    if (d.outcome == PlanOutcome::Shifted) {
      ASSERT_FALSE(braking);  // after braking there is nothing to shift
      ASSERT_LT(age, stages);
      // Stage `age` of the applied plan, published as the shifted plan.
      EXPECT_EQ(d.input[0], applied.inputs[2 * static_cast<std::size_t>(age)]);
      EXPECT_EQ(d.input[1], applied.inputs[2 * static_cast<std::size_t>(age) + 1]);
      EXPECT_EQ(d.plan->status, messages::PlanStatus::FallbackShifted);
    } else {
      ASSERT_EQ(d.outcome, PlanOutcome::SafeStop);
      EXPECT_EQ(d.plan->status, messages::PlanStatus::SafeStop);
      EXPECT_EQ(d.input[0], s.game.vehicles[0].input_lower[0]);  // full braking
      braking = true;
    }
    EXPECT_EQ(&car.contingency().plan(), d.plan);  // what it decided is what it follows
  }
  const CarCounts& c = car.counts();
  EXPECT_EQ(c.applied, 1);
  EXPECT_EQ(c.shifted + c.safe_stops, steps);
  EXPECT_GE(c.safe_stops, 3);  // at least from fallback_stages on
  EXPECT_EQ(c.failed_check + c.failed_status, steps);
}

TEST_F(CarTest, CyclesNotPlannedFromAgeTheFollowedPlan) {
  ASSERT_EQ(car.decide(car.solve(s.initial_states, 0, 0)).outcome, PlanOutcome::Applied);
  // A refused plan three cycles later (two states lost): the fallback is three
  // stages old, whichever it is; four more and the plan is used up.
  const CarDecision& late = car.decide(car.solve(doomed, 3, 0));
  EXPECT_EQ(late.plan->fallback_age, 3u);
  const CarDecision& used_up = car.decide(car.solve(doomed, 3 + 4, 0));
  EXPECT_GE(used_up.plan->fallback_age, static_cast<std::uint32_t>(s.game.fallback_stages));
  EXPECT_EQ(used_up.outcome, PlanOutcome::SafeStop);
  // A safe stop sent without a solve (no world state): nothing to shift.
  ASSERT_EQ(car.decide(car.solve(s.initial_states, 8, 0)).outcome, PlanOutcome::Applied);
  EXPECT_EQ(car.stop_without_state(9, 0).status, messages::PlanStatus::SafeStop);
  EXPECT_EQ(car.decide(car.solve(doomed, 10, 0)).outcome, PlanOutcome::SafeStop);
  // A new run: nothing is followed.
  car.new_run();
  EXPECT_FALSE(car.contingency().has_plan());
}

// A missed deadline publishes the contingency's shifted plan, and it is what the
// car follows: the next refusal shifts it on, it does not start over.
TEST_F(CarTest, AMissedDeadlinesFallbackIsFollowed) {
  const messages::Plan applied = car.decide(car.solve(s.initial_states, 0, 0)).plan[0];
  const messages::Plan& late = car.fall_back(1, 0, doomed[0]);
  EXPECT_EQ(late.status, messages::PlanStatus::FallbackShifted);
  EXPECT_EQ(late.inputs[0], applied.inputs[2]);
  EXPECT_EQ(&car.contingency().plan(), &late);
  const CarDecision& d = car.decide(car.solve(doomed, 2, 0));
  EXPECT_EQ(d.plan->fallback_age, 2u);
  if (d.outcome == PlanOutcome::Shifted) {
    EXPECT_EQ(d.input[0], applied.inputs[4]);
  }
}

// With the product form a car on a deadline applies converged plans only: a plan
// stopped by its iteration limit is refused for its status, and the car follows
// its last plan shifted on. Under Always it is applied.
TEST(Car, ConvergedAcceptanceRefusesAPlanStoppedByALimit) {
  const scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  planning::GpgPlannerOptions options;
  options.solver = solver::with_limit_mode(s.solver, solver::LimitMode::Deterministic);
  CarOptions converged = default_car_options(s.game);
  ASSERT_EQ(converged.acceptance, PlanAcceptance::Always);
  converged.acceptance = PlanAcceptance::Converged;
  Car car(s.game, 0, s.game.parameter_values(), options, converged);
  ASSERT_EQ(car.decide(car.solve(s.initial_states, 0, 0)).outcome, PlanOutcome::Applied);
  car.planner().solver_options().max_evaluations = 3;
  const SolvedPlan& stopped = car.solve(s.initial_states, 1, 0);
  ASSERT_NE(stopped.stats.status, solver::SolverStatus::Converged);
  EXPECT_FALSE(stopped.check.has_value());
  const CarDecision& d = car.decide(stopped);
  EXPECT_EQ(d.outcome, PlanOutcome::Shifted);
  EXPECT_EQ(d.refusal, CarDecision::Refusal::Status);
  EXPECT_NE(car.describe_refusal(d, stopped).find("did not converge"), std::string::npos);

  Car always(s.game, 0, s.game.parameter_values(), options, default_car_options(s.game));
  always.planner().solver_options().max_evaluations = 3;
  EXPECT_EQ(always.decide(always.solve(s.initial_states, 0, 0)).outcome, PlanOutcome::Applied);
}

TEST(Car, RefusesAVehicleThatDoesNotDecide) {
  const scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  EXPECT_THROW(Car(s.game, 2, s.game.parameter_values(), {}, default_car_options(s.game)),
               std::invalid_argument);  // blue, an obstacle
}

// The car's thread's half allocates nothing once warm, refusals and fallbacks
// included (the planner service's cycle thread runs it within the deadline).
TEST_F(CarTest, DecidingAllocatesNothingOnceWarm) {
  SolvedPlan good = car.solve(s.initial_states, 0, 0);
  SolvedPlan bad = car.solve(doomed, 1, 0);
  const auto decisions = [&](std::uint64_t base) {
    for (std::uint64_t k = 0; k < 8; ++k) {
      good.plan.cycle = bad.plan.cycle = base + k;
      (void)car.decide(k % 4 == 0 ? good : bad);
    }
    (void)car.fall_back(base + 8, 0, doomed[0]);
    (void)car.stop_without_state(base + 9, 0);
  };
  decisions(10);
  const long before = gpgstack_allocation_count();
  decisions(30);
  EXPECT_EQ(gpgstack_allocation_count(), before);
}

}  // namespace
}  // namespace gpgstack::car
