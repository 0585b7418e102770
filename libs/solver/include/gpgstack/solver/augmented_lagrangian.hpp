#pragma once
// The function the ALM's inner solver minimizes, for fixed multipliers y and
// penalties Σ (ALM group) and Σ₂ (quadratic-penalty group):
//
//   ψ(x) = f(x) + ½‖d(x)‖²_Σ + ½‖h(x)‖²_Σ₂,   d = ζ − Π_D(ζ),  ζ = g(x) + Σ⁻¹y,
//   ∇ψ(x) = ∇f(x) + J_g(x)ᵀ ŷ + J_h(x)ᵀ (Σ₂∘h),  ŷ = Σ∘d.
//
// One fused forward evaluation and one fused gradient sweep of the problem per
// gradient; no heap allocation once bound to a problem size.
#include "gpgstack/solver/problem.hpp"
#include "gpgstack/solver/smooth_objective.hpp"

namespace gpgstack::solver {

class AugmentedLagrangian final : public SmoothObjective {
 public:
  /// Binds the problem and the (externally owned) y, Σ, Σ₂, which must outlive
  /// the evaluations and have sizes m, m, p. Allocates work storage on a size change.
  void bind(Problem& problem, const Vec& y, const Vec& sigma, const Vec& sigma_penalty);

  Index size() const override { return dims_.n; }
  const Box& bounds() const override { return problem_->variable_bounds(); }
  double value(crvec x) override;
  double value_and_gradient(crvec x, rvec grad) override;

  /// Constraint state at x: writes g(x) − Π_D(g(x) + Σ⁻¹y) (the ALM error e) and
  /// h(x), and the updated multipliers ŷ = y + Σ∘e. Returns f(x).
  double constraint_state(crvec x, rvec alm_error, rvec penalty_residual, rvec y_next);

  /// Gauss–Newton curvature of ψ, when the problem provides the products: the ALM
  /// term contributes Σ_i J_g,iᵀJ_g,i for the components whose shifted constraint
  /// ζ_i lies outside D_i (or D_i is a point), the penalty group J_hᵀΣ₂J_h.
  bool provides_curvature() const override;
  void prepare_curvature(crvec x) override;
  void curvature_product(crvec v, rvec out) override;

 private:
  // Forward pass: fills g_, h_, d_ and returns ψ.
  double forward(crvec x);

  Problem* problem_ = nullptr;
  const Vec* y_ = nullptr;
  const Vec* sigma_ = nullptr;
  const Vec* sigma_penalty_ = nullptr;
  ProblemDimensions dims_;
  Vec g_, h_, d_, y_hat_, v_, work_;
  Vec curvature_x_, w_g_;  // where the curvature was prepared, and its ALM weights
};

}  // namespace gpgstack::solver
