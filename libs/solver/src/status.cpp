#include "gpgstack/solver/status.hpp"

namespace gpgstack::solver {

std::string_view to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::Unknown: return "unknown";
    case SolverStatus::Converged: return "converged";
    case SolverStatus::MaxIterations: return "max iterations";
    case SolverStatus::TimeLimit: return "time limit";
    case SolverStatus::NotFinite: return "not finite";
    case SolverStatus::NoProgress: return "no progress";
    case SolverStatus::Infeasible: return "infeasible";
  }
  return "invalid status";
}

}  // namespace gpgstack::solver
