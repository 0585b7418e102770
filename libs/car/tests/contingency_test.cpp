// The contingency of a car on the merging scene: the followed plan is shifted on
// while it has stages to apply and then brakes along its path; the planner's
// rollout of that rule is, input for input, what the car's controller applies
// when no newer plan comes; and none of it allocates once warm.
#include "gpgstack/car/contingency.hpp"
#include "gpgstack/car/braking_plans.hpp"
#include "gpgstack/car/car.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include "malloc_counter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace gpgstack::car {
namespace {

class ContingencyTest : public ::testing::Test {
 protected:
  static planning::GpgPlannerOptions deterministic(const scenario::Scenario& sc) {
    planning::GpgPlannerOptions options;
    options.solver = solver::with_limit_mode(sc.solver, solver::LimitMode::Deterministic);
    return options;
  }
  /// Red's plan for cycle 10 from the scene's initial states.
  messages::Plan solved_plan() {
    Car car(s.game, 0, s.game.parameter_values(), deterministic(s), default_car_options(s.game));
    return car.solve(s.initial_states, 10, 7).plan;
  }
  scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
};

TEST_F(ContingencyTest, ShiftsTheFollowedPlanThenStopsSafely) {
  const messages::Plan solved = solved_plan();
  Contingency c(s.game, 0);
  EXPECT_EQ(c.steps_to(11), 1);
  c.follow(solved);
  EXPECT_EQ(c.steps_to(13), 3);
  EXPECT_EQ(c.steps_to(9), 1);  // not later: one step
  const messages::Plan& one = c.shifted(11, 5, std::nullopt);
  EXPECT_EQ(one.status, messages::PlanStatus::FallbackShifted);
  EXPECT_EQ(one.fallback_age, 1u);
  EXPECT_EQ(one.cycle, 11u);
  EXPECT_EQ(one.world_stamp_ns, 5);
  EXPECT_EQ(one.inputs[0], solved.inputs[2]);
  c.follow(one);
  const messages::Plan& three = c.shifted(13, 6, std::nullopt);  // two cycles missed
  EXPECT_EQ(three.fallback_age, 3u);
  EXPECT_EQ(three.inputs[0], solved.inputs[6]);
  c.follow(three);
  const int stages = s.game.fallback_stages;  // then the car brakes
  ASSERT_GT(stages, 3);
  ASSERT_LT(stages, s.game.horizon);
  EXPECT_TRUE(c.can_shift_to(10 + static_cast<std::uint64_t>(stages) - 1));
  EXPECT_FALSE(c.can_shift_to(10 + static_cast<std::uint64_t>(stages)));
  const messages::Plan& last = c.shifted(10 + stages - 1, 7, std::nullopt);
  EXPECT_EQ(last.status, messages::PlanStatus::FallbackShifted);
  EXPECT_EQ(last.inputs[0], solved.inputs[2 * (stages - 1)]);
  const messages::Plan& stop = c.shifted(10 + stages, 7, std::nullopt);
  EXPECT_EQ(stop.status, messages::PlanStatus::SafeStop);
  EXPECT_EQ(stop.fallback_age, static_cast<std::uint32_t>(stages));
  EXPECT_LE(stop.inputs[0], 0.0);
  c.follow(stop);  // after a safe stop nothing is left to shift
  EXPECT_FALSE(c.can_shift_to(10 + static_cast<std::uint64_t>(stages) + 1));
  Contingency empty(s.game, 0);
  EXPECT_THROW(empty.shifted(0, 0, std::nullopt), std::logic_error);
  EXPECT_THROW(empty.stop_where_predicted(0, 0), std::logic_error);
  EXPECT_EQ(empty.shifted(0, 0, s.initial_states[0]).status, messages::PlanStatus::SafeStop);
  EXPECT_THROW(Contingency(s.game, 9), std::invalid_argument);
}

// Used up, the followed plan's fallback brakes along its path from the measured
// state, as the car's controller does without plans and as the check rolled it
// out: every braking state lies on the plan's predicted path (within 2 cm of its
// chords).
TEST_F(ContingencyTest, UsedUpItBrakesAlongTheFollowedPlansPath) {
  const messages::Plan solved = solved_plan();
  Contingency c(s.game, 0);
  c.follow(solved);
  const int stages = s.game.fallback_stages;
  Eigen::Vector4d at_stage;
  ASSERT_TRUE(predicted_state(solved, 0, stages, at_stage));
  const messages::Plan stop = c.shifted(10 + static_cast<std::uint64_t>(stages), 7, at_stage);
  EXPECT_EQ(stop.status, messages::PlanStatus::SafeStop);
  EXPECT_EQ(stop.fallback_age, static_cast<std::uint32_t>(stages));
  ASSERT_EQ(stop.predictions.size(), 1u);
  std::vector<double> path;
  for (const messages::PredictedTrajectory& p : solved.predictions)
    if (p.vehicle_id == 0) path = p.states;
  ASSERT_FALSE(path.empty());
  const auto to_path = [&](double px, double py) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < path.size() / 4; ++k) {
      const Eigen::Vector2d a(path[4 * k], path[4 * k + 1]), b(path[4 * k + 4], path[4 * k + 5]);
      const Eigen::Vector2d p(px, py);
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
    return best;
  };
  const std::vector<double>& braking = stop.predictions[0].states;
  for (std::size_t k = 0; k < braking.size() / 4; ++k)
    EXPECT_LT(to_path(braking[4 * k], braking[4 * k + 1]), 0.02) << "braking state " << k;
  EXPECT_EQ(braking.back(), 0.0) << "it stands";
}

// The one rule, both ways: for the solved plan and for it shifted by 1 … F + 1
// cycles, what the planner rolls out for its check is exactly (bit for bit) what
// the controller applies, step after step, when that plan is the last it gets.
TEST_F(ContingencyTest, TheRolloutIsWhatTheControllerApplies) {
  const messages::Plan solved = solved_plan();
  const game::Vehicle& red = s.game.vehicles[0];
  const int n = s.game.horizon;
  Contingency planner_side(s.game, 0);
  planner_side.follow(solved);
  for (int shifts = 0; shifts <= s.game.fallback_stages + 1; ++shifts) {
    SCOPED_TRACE(shifts);
    const std::uint64_t cycle = 10 + static_cast<std::uint64_t>(shifts);
    Eigen::Vector4d x0;
    ASSERT_TRUE(predicted_state(solved, 0, shifts, x0));
    const messages::Plan plan = shifts == 0 ? solved : planner_side.shifted(cycle, 0, x0);
    std::vector<double> rolled;
    planner_side.rollout(plan, x0, rolled);
    ASSERT_EQ(rolled.size(), 2 * static_cast<std::size_t>(n));
    Contingency controller(s.game, 0);
    controller.follow(plan);
    Eigen::Vector4d x = x0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d u = controller.input(cycle + static_cast<std::uint64_t>(k), x);
      ASSERT_EQ(u[0], rolled[2 * static_cast<std::size_t>(k)]) << "stage " << k;
      ASSERT_EQ(u[1], rolled[2 * static_cast<std::size_t>(k) + 1]) << "stage " << k;
      x = game::rk4_step<double>(red.dynamics, red.dynamics_parameters, s.game.ts, x, u.data());
      if (x[3] < 0.0) x[3] = 0.0;  // as the braking plan has it
    }
    const ControlCounts& counts = controller.counts();
    EXPECT_EQ(counts.from_plan, 1u);
    EXPECT_EQ(
        counts.from_plan + counts.from_shifted_plan,
        static_cast<std::uint64_t>(std::max(1, stages_to_apply(plan, s.game.fallback_stages))));
  }
}

TEST_F(ContingencyTest, AllocatesNothingOnceWarm) {
  const messages::Plan solved = solved_plan();
  Contingency c(s.game, 0);
  std::vector<double> rolled;
  const auto cycle_of_work = [&](std::uint64_t base) {
    c.follow(solved);
    for (std::uint64_t k = 1; k <= 8; ++k) {
      c.follow(c.shifted(solved.cycle + k, 0, s.initial_states[0]));
      c.rollout(c.plan(), s.initial_states[0], rolled);
      (void)c.input(solved.cycle + k + base, s.initial_states[0]);
    }
    c.follow(c.stop_from(solved.cycle + 9, 0, s.initial_states[0]));
    (void)c.stop_where_predicted(solved.cycle + 10, 0);
  };
  cycle_of_work(0);
  const long before = gpgstack_allocation_count();
  cycle_of_work(1);
  EXPECT_EQ(gpgstack_allocation_count(), before);
}

}  // namespace
}  // namespace gpgstack::car
