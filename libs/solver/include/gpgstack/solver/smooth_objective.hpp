#pragma once
// What PANOC minimizes: a smooth function ψ over a box C. The ALM hands PANOC its
// augmented Lagrangian through this interface; a plain box-constrained problem can
// implement it directly.
#include "gpgstack/solver/box.hpp"
#include "gpgstack/solver/types.hpp"

namespace gpgstack::solver {

class SmoothObjective {
 public:
  virtual ~SmoothObjective() = default;

  virtual Index size() const = 0;
  virtual const Box& bounds() const = 0;
  /// ψ(x).
  virtual double value(crvec x) = 0;
  /// ψ(x), and ∇ψ(x) written to `grad`.
  virtual double value_and_gradient(crvec x, rvec grad) = 0;

  /// Optional curvature, for PANOC's Direction::GaussNewtonCg.
  virtual bool provides_curvature() const { return false; }
  /// Evaluates at x what curvature_product needs (called once per direction).
  virtual void prepare_curvature(crvec /*x*/) {}
  /// out = H·v with H ⪰ 0 a model of ∇²ψ at the x of the last prepare_curvature.
  virtual void curvature_product(crvec /*v*/, rvec out) { out.setZero(); }
};

}  // namespace gpgstack::solver
