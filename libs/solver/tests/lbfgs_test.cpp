#include "gpgstack/solver/lbfgs.hpp"

#include <gtest/gtest.h>

namespace gpgstack::solver {
namespace {

// With A diagonal and pairs s = e_i, y = A e_i (A-conjugate), the stored
// directions are inverted exactly and every other one is scaled by H₀ = 1/a_newest.
TEST(Lbfgs, ConjugatePairsInvertTheStoredDirectionsExactly) {
  const Index n = 6;
  const Vec a = (Vec(n) << 1, 2, 4, 8, 16, 32).finished();
  Lbfgs lbfgs;
  lbfgs.configure(n, {.memory = 4});
  for (Index i = 0; i < n; ++i) {  // 6 pairs into memory 4: the buffer wraps
    const Vec s = Vec::Unit(n, i);
    ASSERT_TRUE(lbfgs.update(s, a.cwiseProduct(s)));
  }
  EXPECT_EQ(lbfgs.stored_pairs(), 4);
  Vec q(n);
  ASSERT_TRUE(lbfgs.apply(Vec::Ones(n), q));
  // Pairs 2..5 are stored; directions 0 and 1 get H₀ = 1/a_5.
  for (Index i = 0; i < n; ++i) {
    const double expected = i >= 2 ? 1.0 / a[i] : 1.0 / a[5];
    EXPECT_NEAR(q[i], expected, 1e-15) << "component " << i;
  }
}

TEST(Lbfgs, SatisfiesTheSecantEquationOfTheNewestPairAndStaysPositiveDefinite) {
  const Index n = 10;
  std::srand(3);
  const Mat m = Mat::Random(n, n);
  const Mat a = m.transpose() * m + Mat::Identity(n, n);
  Lbfgs lbfgs;
  lbfgs.configure(n, {.memory = 5});
  Vec s, y;
  for (int k = 0; k < 8; ++k) {
    s = Vec::Random(n);
    y = a * s;
    ASSERT_TRUE(lbfgs.update(s, y));
  }
  Vec q(n);
  ASSERT_TRUE(lbfgs.apply(y, q));
  EXPECT_LT((q - s).norm(), 1e-10 * s.norm());
  for (int k = 0; k < 20; ++k) {
    const Vec v = Vec::Random(n);
    ASSERT_TRUE(lbfgs.apply(v, q));
    EXPECT_GT(v.dot(q), 0.0);
  }
}

TEST(Lbfgs, CurvatureSafeguardRejectsBadPairs) {
  Lbfgs lbfgs;
  lbfgs.configure(2, {});
  Vec q(2);
  EXPECT_FALSE(lbfgs.apply(Vec::Ones(2), q));                                 // nothing stored yet
  EXPECT_FALSE(lbfgs.update(Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0)));  // yᵀs < 0
  EXPECT_FALSE(lbfgs.update(Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)));   // yᵀs = 0
  EXPECT_FALSE(lbfgs.update(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)));   // s = 0
  EXPECT_FALSE(lbfgs.update(Eigen::Vector2d(1, 0),
                            Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0)));
  EXPECT_EQ(lbfgs.stored_pairs(), 0);
  EXPECT_TRUE(lbfgs.update(Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0)));
  lbfgs.reset();
  EXPECT_EQ(lbfgs.stored_pairs(), 0);
}

TEST(Lbfgs, CautiousUpdateNeedsCurvatureProportionalToTheResidual) {
  Lbfgs lbfgs;
  lbfgs.configure(1, {.cautious_epsilon = 1.0, .cautious_alpha = 1.0});
  // yᵀs/sᵀs = 0.5: accepted while the residual is below 0.5, refused above.
  EXPECT_TRUE(lbfgs.update(Vec::Ones(1), Vec::Constant(1, 0.5), 0.4));
  EXPECT_FALSE(lbfgs.update(Vec::Ones(1), Vec::Constant(1, 0.5), 0.6));
}

TEST(Lbfgs, OptionsCheck) {
  EXPECT_EQ(Lbfgs::Options{}.check(), "");
  EXPECT_EQ(Lbfgs::Options{}.memory, 20);
  EXPECT_NE(Lbfgs::Options{.memory = 0}.check().find("lbfgs.memory = 0"), std::string::npos);
}

}  // namespace
}  // namespace gpgstack::solver

namespace gpgstack::solver {
namespace {

// Masked application: with diagonal curvature the free block is inverted exactly and
// the components outside the mask stay zero; with every component free it is the
// plain two-loop recursion.
TEST(Lbfgs, MaskedApplicationWorksOnTheFreeComponentsOnly) {
  const Index n = 4;
  const Vec a = (Vec(n) << 1, 2, 4, 8).finished();
  Lbfgs lbfgs;
  lbfgs.configure(n, {.memory = 8});
  for (Index i = 0; i < n; ++i)
    ASSERT_TRUE(lbfgs.force_update(Vec::Unit(n, i), a.cwiseProduct(Vec::Unit(n, i))));
  const std::vector<bool> free{true, false, true, false};
  Vec q(n);
  ASSERT_TRUE(lbfgs.apply_masked(Vec::Ones(n), free, q));
  EXPECT_NEAR(q[0], 1.0, 1e-15);
  EXPECT_EQ(q[1], 0.0);
  EXPECT_NEAR(q[2], 0.25, 1e-15);
  EXPECT_EQ(q[3], 0.0);
  Vec full(n), plain(n);
  ASSERT_TRUE(lbfgs.apply_masked(Vec::Ones(n), std::vector<bool>(n, true), full));
  ASSERT_TRUE(lbfgs.apply(Vec::Ones(n), plain));
  EXPECT_LT((full - plain).norm(), 1e-14);
  // Pairs with no curvature on the free set are skipped: none left, no direction.
  Lbfgs only_second;
  only_second.configure(n, {});
  ASSERT_TRUE(only_second.force_update(Vec::Unit(n, 1), Vec::Unit(n, 1)));
  EXPECT_FALSE(only_second.apply_masked(Vec::Ones(n), free, q));
}

}  // namespace
}  // namespace gpgstack::solver
