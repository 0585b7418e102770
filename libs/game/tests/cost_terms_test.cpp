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
  EXPECT_DOUBLE_EQ(feature<double>(SpeedCost{0, 7.0, {}}, red, red, u, car, car),
                   (red[3] - 7.0) * (red[3] - 7.0));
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

#include "gpgstack/game/jet.hpp"

namespace gpgstack::game {
namespace {

// Closed-form gradients of every term against forward-mode AD.
TEST(CostTerms, ClosedFormGradientsMatchAutomaticDifferentiation) {
  const VehicleShape sa{.lr = 2, .lf = 1.5, .width = 2}, sb{.lr = 2.5, .lf = 2, .width = 1.8};
  const double xa[4] = {3.1, 2.2, 0.1, 5}, xb[4] = {6.0, 0.4, -0.05, 4}, u[2] = {0.8, -0.3};
  const std::vector<CostTerm> terms{LaneCost{0, 0.5, {}}, InputCost{0, 1, {}},
                                    HeadwayCost{0, 1, 3.0, {}},
                                    ProximityCost{0, 1, 4.0, 2.0, 1.5, {}}, SpeedCost{0, 6.5, {}}};
  using J = Jet<double, 10>;
  for (const CostTerm& term : terms) {
    J ja[4], jb[4], ju[2];
    for (int i = 0; i < 4; ++i) {
      ja[i] = J(xa[i], i);
      jb[i] = J(xb[i], 4 + i);
    }
    for (int i = 0; i < 2; ++i) ju[i] = J(u[i], 8 + i);
    const J f = feature<J>(term, ja, jb, ju, sa, sb);
    double ga[4] = {}, gb[4] = {}, gu[2] = {};
    add_feature_gradient<double>(term, xa, xb, u, sa, sb, 1.0, ga, gb, gu);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(ga[i], f.v[i], 1e-14) << "term " << term.index() << " xa " << i;
      EXPECT_NEAR(gb[i], f.v[4 + i], 1e-14) << "term " << term.index() << " xb " << i;
    }
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(gu[i], f.v[8 + i], 1e-14) << "term " << term.index();
  }
}

}  // namespace
}  // namespace gpgstack::game
