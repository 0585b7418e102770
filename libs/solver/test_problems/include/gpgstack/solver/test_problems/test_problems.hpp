#pragma once
// Problems with known solutions, shared by the solver's tests, benchmark and demo.
#include "gpgstack/solver/problem.hpp"

#include <cstdint>
#include <string>

namespace gpgstack::solver::test_problems {

/// Chained Rosenbrock over a box: f = Σ 100(x_{i+1} − x_i²)² + (1 − x_i)²,
/// x ∈ [lower, upper]^n. With 1 inside the box the optimum is x = 1, f = 0.
class Rosenbrock final : public Problem {
 public:
  explicit Rosenbrock(Index n = 2, double lower = -2.0, double upper = 2.0);
  /// The classic start (−1.2, 1, −1.2, 1, …).
  Vec start() const;
  ProblemDimensions dimensions() const override { return {n_, 0, 0}; }
  const Box& variable_bounds() const override { return box_; }
  double eval_f(crvec x) override;
  void eval_grad_f(crvec x, rvec grad) override;
  /// f is a sum of squares (10(x_{i+1} − x_i²))² + (1 − x_i)²: 2JᵀJ·v.
  bool provides_gauss_newton_products() const override { return true; }
  void eval_gauss_newton_prod(crvec x, crvec v, crvec w_g, crvec w_h, rvec out) override;

 private:
  Index n_;
  Box box_;
};

/// Hock–Schittkowski problem 71: min x₁x₄(x₁+x₂+x₃) + x₃ subject to
/// x₁x₂x₃x₄ ≥ 25, x₁²+x₂²+x₃²+x₄² = 40, 1 ≤ x ≤ 5; from x₀ = (1, 5, 5, 1).
class Hs071 final : public Problem {
 public:
  static constexpr double optimal_objective = 17.0140173;
  Hs071();
  static Vec start();
  /// x* = (1, 4.7429994, 3.8211503, 1.3794082).
  static Vec solution();
  ProblemDimensions dimensions() const override { return {4, 2, 0}; }
  const Box& variable_bounds() const override { return c_; }
  const Box& constraint_bounds() const override { return d_; }
  double eval_f(crvec x) override;
  void eval_grad_f(crvec x, rvec grad) override;
  void eval_g(crvec x, rvec g) override;
  void eval_grad_g_prod(crvec x, crvec y, rvec out) override;

 private:
  Box c_, d_;
};

/// Where a problem's equality constraints go.
enum class EqualityHandling { Alm, QuadraticPenalty };

/// Random strictly convex QP: min ½xᵀQx + cᵀx s.t. Ex = b, lower ≤ x ≤ upper.
/// c is scaled so that the unconstrained minimizer lies outside the box and some
/// bounds are active; b = E·x_f for a random x_f inside the box, so it is feasible.
class ConvexQp final : public Problem {
 public:
  ConvexQp(Index n, Index equalities, std::uint64_t seed, EqualityHandling handling);
  ProblemDimensions dimensions() const override;
  const Box& variable_bounds() const override { return c_box_; }
  const Box& constraint_bounds() const override { return d_box_; }
  double eval_f(crvec x) override;
  void eval_grad_f(crvec x, rvec grad) override;
  void eval_g(crvec x, rvec g) override;
  void eval_grad_g_prod(crvec x, crvec y, rvec out) override;
  void eval_h(crvec x, rvec h) override;
  void eval_grad_h_prod(crvec x, crvec v, rvec out) override;

  const Mat& Q() const { return q_; }
  const Vec& c() const { return c_; }
  const Mat& E() const { return e_; }
  const Vec& b() const { return b_; }

 private:
  EqualityHandling handling_;
  Mat q_, e_;
  Vec c_, b_;
  Vec qx_;  // work: Q·x without a heap temporary
  Box c_box_, d_box_;
};

/// Strictly convex QP over a box whose optimum x* is built in: components
/// 0, 3, 6, … sit on their lower bound and 1, 4, 7, … on their upper bound with
/// strictly positive bound multipliers; the others are interior. Q is dense, so
/// the active set couples to the free variables.
class BoundActiveQp final : public Problem {
 public:
  BoundActiveQp(Index n, std::uint64_t seed);
  const Vec& solution() const { return x_star_; }
  ProblemDimensions dimensions() const override { return {n_, 0, 0}; }
  const Box& variable_bounds() const override { return box_; }
  double eval_f(crvec x) override;
  void eval_grad_f(crvec x, rvec grad) override;
  /// The exact Hessian Q·v (f is a convex quadratic).
  bool provides_gauss_newton_products() const override { return true; }
  void eval_gauss_newton_prod(crvec x, crvec v, crvec w_g, crvec w_h, rvec out) override;

 private:
  Index n_;
  Mat q_;
  Vec c_, x_star_;
  Vec qx_;  // work: Q·x without a heap temporary
  Box box_;
};

/// min x₁² + x₂² over [0, 1]² with x₁ + x₂ ≥ 3 (ALM) or x₁ + x₂ − 3 = 0 (penalty
/// group): no feasible point.
class InfeasibleBox final : public Problem {
 public:
  explicit InfeasibleBox(EqualityHandling handling);
  ProblemDimensions dimensions() const override;
  const Box& variable_bounds() const override { return c_; }
  const Box& constraint_bounds() const override { return d_; }
  double eval_f(crvec x) override;
  void eval_grad_f(crvec x, rvec grad) override;
  void eval_g(crvec x, rvec g) override;
  void eval_grad_g_prod(crvec x, crvec y, rvec out) override;
  void eval_h(crvec x, rvec h) override;
  void eval_grad_h_prod(crvec x, crvec v, rvec out) override;

 private:
  EqualityHandling handling_;
  Box c_, d_;
};

/// One-dimensional f(x) = (x − 3)² − √(2 − x) over [0, 5], defined (finite) only for
/// x ≤ 2: the user's function returns NaN on part of the box.
///   PartialDomain: as above; with s = √(2 − x), f' = 0 is 4s³ + 4s − 1 = 0, so the
///                  minimizer is x = 2 − s² (≈ 1.94396) for the real root s (Cardano).
///   AlwaysNan:     f is NaN everywhere.
///   NanGradient:   f is finite, ∇f is NaN everywhere.
///   NanOutsideBox: f(x) = x^1.5 + x, NaN for x < 0, just outside the box [0, 5];
///                  the minimizer is the bound x = 0.
class NanProblem final : public Problem {
 public:
  enum class Kind { PartialDomain, AlwaysNan, NanGradient, NanOutsideBox };
  static double partial_domain_solution();
  static double partial_domain_objective();
  explicit NanProblem(Kind kind);
  ProblemDimensions dimensions() const override { return {1, 0, 0}; }
  const Box& variable_bounds() const override { return box_; }
  double eval_f(crvec x) override;
  void eval_grad_f(crvec x, rvec grad) override;

 private:
  Kind kind_;
  Box box_;
};

}  // namespace gpgstack::solver::test_problems
