#pragma once
// The test problems by name, each with its start point and the solver options it
// is run with, so the demo and the benchmark solve exactly the same instances.
#include "gpgstack/solver/alm_solver.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gpgstack::solver::test_problems {

struct CatalogueEntry {
  std::string name;
  std::string description;
  std::unique_ptr<Problem> problem;
  Vec start;
  AlmSolver::Options options;
  /// What a correct solve ends with.
  SolverStatus expected_status = SolverStatus::Converged;
};

/// All entries, freshly constructed.
std::vector<CatalogueEntry> catalogue();
/// Names of all entries, in catalogue order.
std::vector<std::string> catalogue_names();
/// The entry of that name; throws std::invalid_argument naming the known ones.
CatalogueEntry catalogue_entry(const std::string& name);

}  // namespace gpgstack::solver::test_problems
