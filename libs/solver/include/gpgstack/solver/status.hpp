#pragma once
#include "gpgstack/names/name_table.hpp"

#include <optional>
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
  /// Evaluation limit (max_evaluations) reached before convergence: the
  /// machine-independent counterpart of TimeLimit.
  EvaluationLimit,
  /// The problem's functions returned NaN or ±inf where the solver needed a value.
  NotFinite,
  /// The iterate stopped moving for `max_no_progress` consecutive iterations.
  NoProgress,
  /// Constraints stay violated although every violated component's penalty has
  /// reached its maximum: the problem is (locally) infeasible or badly scaled.
  Infeasible,
};

/// The names of the statuses in logs, reports and files.
inline constexpr names::NameTable kSolverStatusNames{
    std::pair{SolverStatus::Unknown, std::string_view("unknown")},
    std::pair{SolverStatus::Converged, std::string_view("converged")},
    std::pair{SolverStatus::MaxIterations, std::string_view("max_iterations")},
    std::pair{SolverStatus::TimeLimit, std::string_view("time_limit")},
    std::pair{SolverStatus::EvaluationLimit, std::string_view("evaluation_limit")},
    std::pair{SolverStatus::NotFinite, std::string_view("not_finite")},
    std::pair{SolverStatus::NoProgress, std::string_view("no_progress")},
    std::pair{SolverStatus::Infeasible, std::string_view("infeasible")}};

constexpr std::string_view to_string(SolverStatus status) {
  return kSolverStatusNames.name(status);
}
constexpr std::optional<SolverStatus> parse_solver_status(std::string_view text) {
  return kSolverStatusNames.parse(text);
}

/// A limit on the work stopped the call (iterations, wall clock or evaluations).
constexpr bool is_limit(SolverStatus status) {
  return status == SolverStatus::MaxIterations || status == SolverStatus::TimeLimit ||
         status == SolverStatus::EvaluationLimit;
}

}  // namespace gpgstack::solver
