#include "gpgstack/solver/test_problems/catalogue.hpp"

#include "gpgstack/solver/test_problems/test_problems.hpp"

#include <stdexcept>

namespace gpgstack::solver::test_problems {

namespace {

// ε = δ = 1e-8 and room for the inner solver: the settings of the tests.
AlmSolver::Options accurate() {
  AlmSolver::Options options;
  options.tolerance = 1e-8;
  options.constraint_tolerance = 1e-8;
  options.inner.max_iterations = 5000;
  return options;
}

template <class P, class... Args>
CatalogueEntry entry(std::string name, std::string description, Vec start, SolverStatus expected,
                     Args&&... args) {
  CatalogueEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.problem = std::make_unique<P>(std::forward<Args>(args)...);
  e.start = std::move(start);
  e.options = accurate();
  e.expected_status = expected;
  return e;
}

}  // namespace

std::vector<CatalogueEntry> catalogue() {
  std::vector<CatalogueEntry> all;
  const auto ok = SolverStatus::Converged;
  all.push_back(entry<Rosenbrock>("rosenbrock-2", "Rosenbrock, n = 2, box [-2, 2]",
                                  Rosenbrock(2).start(), ok, 2));
  all.push_back(entry<Rosenbrock>("rosenbrock-10", "chained Rosenbrock, n = 10, box [-2, 2]",
                                  Rosenbrock(10).start(), ok, 10));
  all.push_back(entry<Rosenbrock>("rosenbrock-bound",
                                  "Rosenbrock, n = 2, box [-2, 0.5]: optimum on a bound",
                                  Rosenbrock(2).start(), ok, 2, -2.0, 0.5));
  all.push_back(entry<Hs071>("hs071", "Hock-Schittkowski 71, f* = 17.0140173", Hs071::start(), ok));
  all.push_back(entry<ConvexQp>("qp-alm", "random convex QP, n = 20, 5 equalities in the ALM",
                                Vec::Zero(20), ok, 20, 5, 1, EqualityHandling::Alm));
  {
    CatalogueEntry e = entry<ConvexQp>(
        "qp-penalty", "random convex QP, n = 20, 5 equalities in the quadratic penalty",
        Vec::Zero(20), ok, 20, 5, 1, EqualityHandling::QuadraticPenalty);
    e.options.tolerance = 1e-6;  // a pure penalty cannot give the ALM's accuracy cheaply
    e.options.constraint_tolerance = 1e-5;
    e.options.quadratic_penalty.max_penalty = 1e12;
    all.push_back(std::move(e));
  }
  all.push_back(entry<BoundActiveQp>("bound-qp", "dense QP, n = 30, 20 active bounds",
                                     Vec::Zero(30), ok, 30, 11));
  all.push_back(entry<NanProblem>("nan-domain", "f is NaN on part of the box (x > 2)", Vec::Zero(1),
                                  ok, NanProblem::Kind::PartialDomain));
  {
    CatalogueEntry e =
        entry<InfeasibleBox>("infeasible", "x in [0,1]^2 with x1 + x2 >= 3", Vec::Zero(2),
                             SolverStatus::Infeasible, EqualityHandling::Alm);
    e.options = AlmSolver::Options{};  // the library defaults: Σ x10 from 1 to 1e9
    all.push_back(std::move(e));
  }
  return all;
}

std::vector<std::string> catalogue_names() {
  std::vector<std::string> names;
  for (const CatalogueEntry& e : catalogue()) names.push_back(e.name);
  return names;
}

CatalogueEntry catalogue_entry(const std::string& name) {
  std::vector<CatalogueEntry> all = catalogue();
  std::string known;
  for (CatalogueEntry& e : all) {
    if (e.name == name) return std::move(e);
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown problem '" + name + "'; known problems: " + known);
}

}  // namespace gpgstack::solver::test_problems
