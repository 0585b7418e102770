#pragma once
// The one problem interface of the solver library:
//
//   minimize f(x)  over x ∈ C (a box)
//   subject to g(x) ∈ D (a box; equalities as lower = upper), handled by the ALM,
//              h(x) = 0, handled by a quadratic penalty ½‖h(x)‖²_Σ₂ (no multipliers),
//
// the form of the paper's GPG: shared collision constraints in the penalty group,
// player-specific constraints in the ALM. Only vector–Jacobian products are asked
// for, never a Jacobian, so a single-shooting OCP answers them with one adjoint sweep.
#include "gpgstack/solver/box.hpp"
#include "gpgstack/solver/types.hpp"

namespace gpgstack::solver {

struct ProblemDimensions {
  Index n = 0;  ///< decision variables x
  Index m = 0;  ///< ALM constraints g(x) ∈ D
  Index p = 0;  ///< quadratic-penalty equalities h(x) = 0
};

/// Evaluations may update internal workspaces (for example a cached forward
/// trajectory), hence non-const. Implementations must not allocate on the heap in
/// the eval_* functions if the solve loop is to stay allocation-free.
class Problem {
 public:
  virtual ~Problem() = default;

  virtual ProblemDimensions dimensions() const = 0;
  /// C: bounds on x (size n).
  virtual const Box& variable_bounds() const = 0;
  /// D: bounds on g(x) (size m). The default is only valid when m = 0.
  virtual const Box& constraint_bounds() const;

  virtual double eval_f(crvec x) = 0;
  virtual void eval_grad_f(crvec x, rvec grad) = 0;

  /// g(x) (size m). Default: nothing (m = 0).
  virtual void eval_g(crvec x, rvec g);
  /// out = J_g(x)ᵀ y (size n). Default: out = 0.
  virtual void eval_grad_g_prod(crvec x, crvec y, rvec out);

  /// h(x) (size p). Default: nothing (p = 0).
  virtual void eval_h(crvec x, rvec h);
  /// out = J_h(x)ᵀ v (size n). Default: out = 0.
  virtual void eval_grad_h_prod(crvec x, crvec v, rvec out);

  /// Fused forward evaluation: returns f(x) and writes g(x), h(x). Override it when
  /// the three share work (single shooting: one simulation). Default: three calls.
  virtual double eval_f_g_h(crvec x, rvec g, rvec h);

  /// Fused gradient of the Lagrangian-like sum f + yᵀg + vᵀh:
  /// grad = ∇f(x) + J_g(x)ᵀ y + J_h(x)ᵀ v. The solvers call it only right after
  /// eval_f_g_h at the same x, so an override may reuse that forward pass (one
  /// adjoint sweep). `work` is scratch of size n. Default: three calls.
  virtual void eval_grad_lagrangian(crvec x, crvec y, crvec v, rvec grad, rvec work);

  /// Optional, for PANOC's Direction::GaussNewtonCg: whether eval_gauss_newton_prod
  /// is implemented.
  virtual bool provides_gauss_newton_products() const { return false; }
  /// A positive semidefinite model of the augmented Lagrangian's Hessian times v:
  ///   out = H_f(x)·v + J_g(x)ᵀ(w_g ∘ J_g(x)·v) + J_h(x)ᵀ(w_h ∘ J_h(x)·v),
  /// where H_f ⪰ 0 approximates ∇²f (2JᵀJ for a least-squares f = ‖r‖²). The
  /// constraints' own curvature is left out (Gauss–Newton). w_g (size m) and w_h
  /// (size p) are ≥ 0. The default throws std::logic_error.
  virtual void eval_gauss_newton_prod(crvec x, crvec v, crvec w_g, crvec w_h, rvec out);
};

}  // namespace gpgstack::solver
