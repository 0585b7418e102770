#include "gpgstack/planning/safe_stop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gpgstack::planning {
namespace {

game::Vehicle bicycle() {
  game::Vehicle v;
  v.dynamics = game::DynamicsModel::KinematicBicycle;
  v.input_lower = {-4.0, -0.4};
  v.input_upper = {2.0, 0.4};
  return v;
}

TEST(SafeStop, BrakesWithinTheBoundsToAStandstillWithoutReversing) {
  std::vector<double> inputs, states;
  safe_stop_plan(bicycle(), 0.2, Eigen::Vector4d(10.0, 3.0, 0.0, 12.0), 25, {}, inputs, states);
  ASSERT_EQ(inputs.size(), 50u);
  ASSERT_EQ(states.size(), 4u * 26);
  EXPECT_DOUBLE_EQ(inputs[0], -4.0);  // full braking at 12 m/s
  for (int k = 0; k < 25; ++k) {
    EXPECT_GE(inputs[2 * k], -4.0);
    EXPECT_LE(inputs[2 * k], 0.0);
    EXPECT_GE(states[4 * (k + 1) + 3], 0.0) << "reversed at step " << k;
    EXPECT_LE(states[4 * (k + 1) + 3], states[4 * k + 3] + 1e-12) << "sped up at step " << k;
    EXPECT_DOUBLE_EQ(states[4 * (k + 1) + 1], 3.0);  // heading 0: stays in its lane
  }
  EXPECT_LT(states[4 * 25 + 3], 1e-9);  // 12 m/s at 4 m/s² stops within 3 s < 5 s
}

TEST(SafeStop, SteersBackToTheLaneHeadingWithinTheSteeringBounds) {
  std::vector<double> inputs, states;
  safe_stop_plan(bicycle(), 0.2, Eigen::Vector4d(0.0, 1.0, 0.3, 10.0), 15, {}, inputs, states);
  EXPECT_DOUBLE_EQ(inputs[1], -0.3);
  for (int k = 0; k < 15; ++k) EXPECT_LE(std::abs(inputs[2 * k + 1]), 0.4);
  EXPECT_LT(std::abs(states[4 * 15 + 2]), std::abs(0.3));
}

TEST(SafeStop, RefusesANonFiniteState) {
  std::vector<double> inputs, states;
  EXPECT_THROW(safe_stop_plan(bicycle(), 0.2,
                              Eigen::Vector4d(0.0, std::numeric_limits<double>::quiet_NaN(), 0, 1),
                              15, {}, inputs, states),
               std::invalid_argument);
  EXPECT_THROW(safe_stop_plan(bicycle(), 0.2, Eigen::Vector4d::Zero(), 0, {}, inputs, states),
               std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::planning
