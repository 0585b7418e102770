#include "gpgstack/game/cost_terms.hpp"

#include <gtest/gtest.h>

namespace gpgstack::game {
namespace {

const VehicleShape car{.lr = 2, .lf = 2, .width = 2};

TEST(CostTerms, FeatureValues) {
  const double red[4] = {3, 3, 0, 5}, yellow[4] = {0, 0, 0, 5}, blue[4] = {7, 0, 0, 5};
  const double u[2] = {1.0, -0.2};
  EXPECT_DOUBLE_EQ(feature<double>(LaneCost{0, 0.0, {}}, red, red, u, car, car), 9.0);
  EXPECT_DOUBLE_EQ(feature<double>(LaneCost{0, 3.0, {}}, red, red, u, car, car), 0.0);
  EXPECT_DOUBLE_EQ(feature<double>(InputCost{0, 1, {}}, red, red, u, car, car), 0.04);
  // Headway yellow → blue: gap 7 − 4 = 3 bumper to bumper, desired 3: zero.
  EXPECT_DOUBLE_EQ(feature<double>(HeadwayCost{1, 2, 3.0, {}}, yellow, blue, u, car, car), 0.0);
  const double closer[4] = {5, 0, 0, 5};
  EXPECT_DOUBLE_EQ(feature<double>(HeadwayCost{1, 2, 3.0, {}}, yellow, closer, u, car, car), 4.0);
  // The reference's check values at the initial scene: red–blue 0.073263, red–yellow 0.175748.
  const ProximityCost g{0, 2, 4.0, 2.0, 1.5, {}};
  EXPECT_NEAR(feature<double>(g, red, blue, u, car, car), 0.073263, 1e-6);
  EXPECT_NEAR(feature<double>(ProximityCost{0, 1, 4.0, 2.0, 1.5, {}}, red, yellow, u, car, car),
              0.175748, 1e-6);
}

TEST(CostTerms, SupportNamesTheVehiclesAndInputRead) {
  const TermSupport s = support(HeadwayCost{1, 2, 3.0, {}});
  EXPECT_EQ(s.first, 1);
  EXPECT_EQ(s.second, 2);
  EXPECT_EQ(s.input, -1);
  EXPECT_EQ(support(InputCost{0, 1, {}}).input, 1);
  EXPECT_EQ(weight_of(LaneCost{0, 0, {3, 1.0}}).parameter, 3);
}

}  // namespace
}  // namespace gpgstack::game
