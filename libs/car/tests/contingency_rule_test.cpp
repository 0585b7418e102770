// The rule on plan messages: shifting a plan on, how many of its stages a car
// applies, and the safe-stop plan.
#include "gpgstack/car/braking_plans.hpp"
#include "gpgstack/car/contingency.hpp"
#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpgstack::car {
namespace {

TEST(ContingencyRule, AShiftedPlanStartsAtTheNextStageAndCountsItsAge) {
  messages::Plan plan = messages::samples::plan(1, 15);
  plan.status = messages::PlanStatus::Solved;
  plan.fallback_age = 0;
  const messages::Plan solved = plan;
  shift_plan(plan);
  EXPECT_EQ(plan.status, messages::PlanStatus::FallbackShifted);
  EXPECT_EQ(plan.fallback_age, 1u);
  for (int k = 0; k < 14; ++k) {
    EXPECT_EQ(plan.inputs[2 * k], solved.inputs[2 * k + 2]);
    EXPECT_EQ(plan.inputs[2 * k + 1], solved.inputs[2 * k + 3]);
  }
  EXPECT_EQ(plan.inputs[28], 0.0);
  EXPECT_EQ(plan.inputs[29], 0.0);
  for (std::size_t p = 0; p < plan.predictions.size(); ++p) {
    const auto& x = plan.predictions[p].states;
    const auto& x0 = solved.predictions[p].states;
    for (int i = 0; i < 4 * 15; ++i) EXPECT_EQ(x[i], x0[i + 4]);
    const double* last = &x0[4 * 15];  // the padded state moves the last one on
    EXPECT_DOUBLE_EQ(x[4 * 15], last[0] + 0.2 * last[3] * std::cos(last[2]));
    EXPECT_DOUBLE_EQ(x[4 * 15 + 1], last[1] + 0.2 * last[3] * std::sin(last[2]));
  }
  EXPECT_EQ(messages::validate(plan), "");
  EXPECT_TRUE(has_solved_stage(plan, 5));
  for (int k = 1; k < 4; ++k) shift_plan(plan);
  EXPECT_TRUE(has_solved_stage(plan, 5));  // 4 shifts of the 5 a car makes
  shift_plan(plan);
  EXPECT_FALSE(has_solved_stage(plan, 5));
  EXPECT_TRUE(has_solved_stage(plan, 15));
  for (int k = 5; k < 15; ++k) shift_plan(plan);
  EXPECT_EQ(plan.fallback_age, 15u);
  EXPECT_FALSE(has_solved_stage(plan, 100));  // no more than the horizon
  plan.inputs.pop_back();
  EXPECT_THROW(shift_plan(plan), std::invalid_argument);
}

TEST(ContingencyRule, ASafeStopPlanIsValidAndBrakes) {
  const scenario::Scenario s = scenario::load_scenario(scenario::testing::merging_path());
  messages::Plan plan = messages::samples::plan(1, 15);
  safe_stop(s.game, 0, s.initial_states[0], {}, plan);
  EXPECT_EQ(plan.status, messages::PlanStatus::SafeStop);
  EXPECT_EQ(plan.vehicle_id, 0);
  ASSERT_EQ(plan.predictions.size(), 1u);
  EXPECT_EQ(messages::validate(plan), "");
  EXPECT_LT(plan.inputs[0], 0.0);
  Eigen::Vector4d x;
  ASSERT_TRUE(predicted_state(plan, 0, 15, x));
  EXPECT_LT(x[3], s.initial_states[0][3]);
  EXPECT_FALSE(predicted_state(plan, 1, 0, x));
  EXPECT_THROW(safe_stop(s.game, 9, s.initial_states[0], {}, plan), std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::car
