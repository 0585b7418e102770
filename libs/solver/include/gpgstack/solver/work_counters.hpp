#pragma once
// The work of a solver call, counted the same way on every machine: the one
// definition of these counters, kept by a PANOC call (PanocStats) and summed over
// the inner solves of an ALM call (AlmStats::inner) with operator+=.

namespace gpgstack::solver {

struct WorkCounters {
  int iterations = 0;
  int objective_evaluations = 0;  ///< ψ only
  int gradient_evaluations = 0;   ///< ψ and ∇ψ together
  /// GaussNewtonCg: curvature (Hessian-model) products, CG iterations included.
  int curvature_products = 0;
  /// Times L was doubled because the quadratic upper bound failed.
  int step_size_backtracks = 0;
  /// Iterations where the quasi-Newton candidate was refused and the plain FB step taken.
  int linesearch_failures = 0;
  /// L-BFGS pairs refused by the curvature safeguard.
  int lbfgs_rejected = 0;

  /// The calls to the objective that the evaluation limits count: ψ, ψ with ∇ψ,
  /// and curvature products, one each.
  constexpr int evaluations() const {
    return objective_evaluations + gradient_evaluations + curvature_products;
  }

  constexpr WorkCounters& operator+=(const WorkCounters& o) {
    iterations += o.iterations;
    objective_evaluations += o.objective_evaluations;
    gradient_evaluations += o.gradient_evaluations;
    curvature_products += o.curvature_products;
    step_size_backtracks += o.step_size_backtracks;
    linesearch_failures += o.linesearch_failures;
    lbfgs_rejected += o.lbfgs_rejected;
    return *this;
  }
  friend constexpr bool operator==(const WorkCounters&, const WorkCounters&) = default;
};

}  // namespace gpgstack::solver
