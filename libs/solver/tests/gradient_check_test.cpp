#include "gpgstack/solver/gradient_check.hpp"
#include "gpgstack/solver/test_problems/test_problems.hpp"

#include <gtest/gtest.h>

namespace gpgstack::solver {
namespace {

using namespace test_problems;
constexpr double kTol = 1e-6;

TEST(GradientCheck, TestProblemsHaveExactGradients) {
  Rosenbrock rosenbrock(6);
  Vec x = rosenbrock.start();
  EXPECT_LT(check_gradients(rosenbrock, x).max(), kTol);

  Hs071 hs71;
  EXPECT_LT(check_gradients(hs71, Hs071::start()).max(), kTol);
  EXPECT_LT(check_gradients(hs71, Eigen::Vector4d(1.3, 2.1, 4.2, 3.3)).max(), kTol);

  for (EqualityHandling handling : {EqualityHandling::Alm, EqualityHandling::QuadraticPenalty}) {
    ConvexQp qp(12, 4, 7, handling);
    EXPECT_LT(check_gradients(qp, Vec::LinSpaced(12, -0.9, 0.8)).max(), kTol);
    InfeasibleBox infeasible(handling);
    EXPECT_LT(check_gradients(infeasible, Eigen::Vector2d(0.3, 0.7)).max(), kTol);
  }

  BoundActiveQp bound_qp(9, 3);
  EXPECT_LT(check_gradients(bound_qp, Vec::LinSpaced(9, -0.5, 0.5)).max(), kTol);

  NanProblem nan_problem(NanProblem::Kind::PartialDomain);
  EXPECT_LT(check_gradients(nan_problem, Vec::Constant(1, 1.0)).max(), kTol);
}

// The checker itself must catch a wrong derivative.
class WrongGradient final : public Problem {
 public:
  ProblemDimensions dimensions() const override { return {2, 0, 1}; }
  const Box& variable_bounds() const override { return box_; }
  double eval_f(crvec x) override { return x[0] * x[0] * x[1]; }
  void eval_grad_f(crvec x, rvec grad) override {
    grad[0] = 2 * x[0] * x[1];
    grad[1] = x[0] * x[0];
  }
  void eval_h(crvec x, rvec h) override { h[0] = std::sin(x[0]) + x[1]; }
  void eval_grad_h_prod(crvec x, crvec v, rvec out) override {
    out[0] = v[0] * std::sin(x[0]);  // wrong: should be cos
    out[1] = v[0];
  }

 private:
  Box box_ = Box::unbounded(2);
};

TEST(GradientCheck, DetectsAWrongJacobianProduct) {
  WrongGradient problem;
  const GradientCheckResult result = check_gradients(problem, Eigen::Vector2d(0.7, -0.3));
  EXPECT_LT(result.grad_f, kTol);
  EXPECT_GT(result.grad_h_prod, 1e-2);
}

}  // namespace
}  // namespace gpgstack::solver
