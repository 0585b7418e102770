// Braking along a plan's path (PathStop): the braking car stays on the path the
// plan would have driven, where the safe stop, which steers back to the lane
// heading at once, leaves it; it stops; past the path's end and without a path it
// is the safe stop; a car that does not steer only brakes; bad input is named; it
// allocates nothing once sized.
#include "gpgstack/planning/path_stop.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "malloc_counter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace gpgstack::planning {
namespace {

game::Vehicle bicycle() {
  game::Vehicle v;
  v.name = "car";
  v.role = game::VehicleRole::Autonomous;
  v.dynamics = game::DynamicsModel::KinematicBicycle;
  v.shape = {2.0, 2.0, 2.0};
  v.input_lower = {-2.0, -0.5};
  v.input_upper = {2.0, 0.5};
  return v;
}

constexpr double kTs = 0.2;
constexpr int kStages = 15;

/// A lane change to the right at 5 m/s: steer right, then back, as red's plans
/// that merge do. Fills the plan's inputs (stage-major, 2 each) and its states.
void lane_change(std::vector<double>& inputs, std::vector<double>& states) {
  const game::Vehicle car = bicycle();
  inputs.assign(2 * kStages, 0.0);
  states.assign(4 * (kStages + 1), 0.0);
  Eigen::Vector4d x(0.0, 3.0, 0.0, 5.0);
  for (int i = 0; i < 4; ++i) states[i] = x[i];
  for (int k = 0; k < kStages; ++k) {
    inputs[2 * k + 1] = k < 5 ? -0.12 : (k < 10 ? 0.12 : 0.0);
    x = game::rk4_step<double>(car.dynamics, car.dynamics_parameters, kTs, x, &inputs[2 * k]);
    for (int i = 0; i < 4; ++i) states[4 * (k + 1) + i] = x[i];
  }
}

/// The distance from (px, py) to the plan's path, sampled finely between its
/// states by its own dynamics.
double distance_to_path(const std::vector<double>& inputs, const std::vector<double>& states,
                        double px, double py) {
  const game::Vehicle car = bicycle();
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kStages; ++k) {
    Eigen::Vector4d x(states[4 * k], states[4 * k + 1], states[4 * k + 2], states[4 * k + 3]);
    for (int s = 0; s <= 40; ++s) {
      best = std::min(best, std::hypot(x[0] - px, x[1] - py));
      x = game::rk4_step<double>(car.dynamics, car.dynamics_parameters, kTs / 40, x,
                                 &inputs[2 * k]);
    }
  }
  return best;
}

TEST(PathStop, BrakesOnThePlansPathWhereTheSafeStopLeavesIt) {
  std::vector<double> plan_inputs, plan_states;
  lane_change(plan_inputs, plan_states);
  const int from = 3;  // half way into the steering to the right
  PathStop stop(kStages);
  stop.set_path(plan_states.data() + 4 * from, 4, plan_inputs.data() + 2 * from + 1, 2,
                kStages - from, kTs);
  EXPECT_NEAR(stop.length(), 5.0 * kTs * (kStages - from), 1e-9);
  const Eigen::Vector4d x0(plan_states[4 * from], plan_states[4 * from + 1],
                           plan_states[4 * from + 2], plan_states[4 * from + 3]);
  std::vector<double> inputs, states, safe_inputs, safe_states;
  path_stop_plan(bicycle(), kTs, x0, kStages, {}, stop, inputs, states);
  safe_stop_plan(bicycle(), kTs, x0, kStages, {}, safe_inputs, safe_states);

  double worst_path = 0.0, worst_safe = 0.0;
  for (int k = 0; k <= kStages; ++k) {
    worst_path = std::max(
        worst_path, distance_to_path(plan_inputs, plan_states, states[4 * k], states[4 * k + 1]));
    worst_safe = std::max(worst_safe, distance_to_path(plan_inputs, plan_states, safe_states[4 * k],
                                                       safe_states[4 * k + 1]));
    EXPECT_LE(inputs[2 * k], 0.0) << "stage " << k << ": it brakes";
  }
  // 1.2 cm where the plan's steering flips from right to left: within the 2 cm the
  // exact model keeps beyond its margin (tolerance_allowance).
  EXPECT_LT(worst_path, 0.02) << "the braking car keeps to the plan's path";
  EXPECT_GT(worst_safe, 0.1) << "the safe stop steers off it (the case PathStop is for)";
  // It stands within 5²/(2·2) = 6.25 m of where it began, short of the path's end.
  EXPECT_EQ(states[4 * kStages + 3], 0.0);
  EXPECT_NEAR(stop.progress(), 6.25, 0.05);
  EXPECT_LT(stop.progress(), stop.length());
}

TEST(PathStop, PastThePathsEndAndWithoutAPathItIsTheSafeStop) {
  const game::Vehicle car = bicycle();
  std::vector<double> plan_inputs, plan_states;
  lane_change(plan_inputs, plan_states);
  PathStop stop(kStages);
  // Two stages of path (2 m) from 5 m/s: the car brakes 6.25 m, past its end.
  stop.set_path(plan_states.data(), 4, plan_inputs.data() + 1, 2, 2, kTs);
  const Eigen::Vector4d on(0.0, 3.0, 0.0, 5.0);
  EXPECT_DOUBLE_EQ(stop.input(car, kTs, on, {})[1], plan_inputs[1]);
  stop.advance(5.0, 4.6, kTs);
  stop.advance(4.6, 4.2, kTs);
  stop.advance(4.2, 3.8, kTs);
  const Eigen::Vector4d past(2.7, 2.9, -0.2, 3.8);
  EXPECT_EQ(stop.input(car, kTs, past, {}), safe_stop_input(car, kTs, past, {}));
  stop.clear_path();
  EXPECT_EQ(stop.input(car, kTs, on, {}), safe_stop_input(car, kTs, on, {}));
  stop.set_path(plan_states.data(), 4, plan_inputs.data() + 1, 2, 0, kTs);
  EXPECT_EQ(stop.input(car, kTs, past, {}), safe_stop_input(car, kTs, past, {}));
}

TEST(PathStop, ACarThatDoesNotSteerOnlyBrakes) {
  game::Vehicle car = bicycle();
  car.dynamics = game::DynamicsModel::DoubleIntegrator;
  car.input_lower = {-2.0};
  car.input_upper = {2.0};
  std::vector<double> plan_inputs, plan_states;
  lane_change(plan_inputs, plan_states);
  PathStop stop(kStages);
  stop.set_path(plan_states.data(), 4, nullptr, 2, kStages, kTs);
  const Eigen::Vector4d x(0.0, 0.0, 0.0, 4.0);
  EXPECT_EQ(stop.input(car, kTs, x, {}), safe_stop_input(car, kTs, x, {}));
}

TEST(PathStop, BadInputIsNamed) {
  PathStop stop(kStages);
  std::vector<double> plan_inputs, plan_states;
  lane_change(plan_inputs, plan_states);
  EXPECT_THROW(stop.set_path(plan_states.data(), 4, plan_inputs.data() + 1, 2, -1, kTs),
               std::invalid_argument);
  plan_states[4 * 2 + 3] = std::numeric_limits<double>::quiet_NaN();
  try {
    stop.set_path(plan_states.data(), 4, plan_inputs.data() + 1, 2, kStages, kTs);
    ADD_FAILURE() << "a NaN speed was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stage 1"), std::string::npos) << e.what();
  }
  std::vector<double> inputs, states;
  EXPECT_THROW(path_stop_plan(bicycle(), kTs, Eigen::Vector4d::Zero(), 0, {}, stop, inputs, states),
               std::invalid_argument);
  EXPECT_THROW(path_stop_plan(bicycle(), kTs,
                              Eigen::Vector4d(0.0, std::numeric_limits<double>::infinity(), 0, 1),
                              kStages, {}, stop, inputs, states),
               std::invalid_argument);
}

TEST(PathStop, AllocatesNothingOnceSized) {
  std::vector<double> plan_inputs, plan_states;
  lane_change(plan_inputs, plan_states);
  const game::Vehicle car = bicycle();
  PathStop stop(kStages);
  std::vector<double> inputs, states;
  const Eigen::Vector4d x0(0.0, 3.0, 0.0, 5.0);
  path_stop_plan(car, kTs, x0, kStages, {}, stop, inputs, states);  // sizes them
  const long before = gpgstack_allocation_count();
  for (int i = 0; i < 3; ++i) {
    stop.set_path(plan_states.data(), 4, plan_inputs.data() + 1, 2, kStages, kTs);
    path_stop_plan(car, kTs, x0, kStages, {}, stop, inputs, states);
  }
  EXPECT_EQ(gpgstack_allocation_count() - before, 0);
}

}  // namespace
}  // namespace gpgstack::planning
