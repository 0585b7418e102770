#pragma once
#include <string_view>

namespace gpgstack::solver {

/// Why a solver call returned.
enum class SolverStatus {
  /// Not run yet.
  Unknown,
  /// Stationarity residual ε (and, for the ALM, the constraint violations δ)
  /// below their tolerances.
  Converged,
  /// Iteration limit reached before convergence.
  MaxIterations,
  /// Wall-clock limit reached before convergence.
  TimeLimit,
  /// The problem's functions returned NaN or ±inf where the solver needed a value.
  NotFinite,
  /// The iterate stopped moving for `max_no_progress` consecutive iterations.
  NoProgress,
  /// Constraints stay violated although every violated component's penalty has
  /// reached its maximum: the problem is (locally) infeasible or badly scaled.
  Infeasible,
};

std::string_view to_string(SolverStatus status);

}  // namespace gpgstack::solver
