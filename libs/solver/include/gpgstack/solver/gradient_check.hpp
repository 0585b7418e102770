#pragma once
// Compares a Problem's derivatives with central finite differences, so each problem
// (test problems here, the GPG's adjoint sweep later) proves its gradients.
#include "gpgstack/solver/problem.hpp"

#include <cstdint>

namespace gpgstack::solver {

struct GradientCheckOptions {
  /// Central-difference step, relative: h_i = step·max(1, |x_i|).
  double step = 1e-6;
  /// Seed of the random y and v used for the products J_gᵀy and J_hᵀv.
  std::uint64_t seed = 1;
};

/// Largest component-wise error |analytic − numeric| / max(1, |numeric|).
struct GradientCheckResult {
  double grad_f = 0.0;       ///< ∇f
  double grad_g_prod = 0.0;  ///< J_gᵀ y against ∇(yᵀg)
  double grad_h_prod = 0.0;  ///< J_hᵀ v against ∇(vᵀh)
  double fused = 0.0;        ///< eval_f_g_h and eval_grad_lagrangian against the separate calls
  double max() const;
};

GradientCheckResult check_gradients(Problem& problem, crvec x,
                                    const GradientCheckOptions& options = {});

}  // namespace gpgstack::solver
