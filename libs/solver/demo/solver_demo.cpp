// Solves test problems with the PANOC + ALM solver and prints each call's stats.
#include "gpgstack/solver/test_problems/catalogue.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

using namespace gpgstack::solver;

namespace {

void print_header() {
  std::printf("%-17s %-13s %5s %6s %9s %9s %9s %16s %10s %s\n", "problem", "status", "outer",
              "inner", "epsilon", "delta", "delta_qp", "objective", "time [ms]", "expected");
}

bool solve_and_print(test_problems::CatalogueEntry& e, bool verbose) {
  AlmSolver solver(e.options);
  AlmIterate it{.x = e.start};
  const AlmStats s = solver.solve(*e.problem, it);
  const bool as_expected = s.status == e.expected_status;
  std::printf(
      "%-17s %-13s %5d %6d %9.2e %9.2e %9.2e %16.10g %10.3f %s\n", e.name.c_str(),
      std::string(to_string(s.status)).c_str(), s.outer_iterations, s.inner.iterations, s.epsilon,
      s.delta, s.delta_penalty, s.objective, s.elapsed.count() * 1e3,
      as_expected ? "yes" : ("NO, expected " + std::string(to_string(e.expected_status))).c_str());
  if (verbose) {
    std::printf("    %s\n    x =", e.description.c_str());
    for (Index i = 0; i < it.x.size(); ++i) std::printf(" %.9g", it.x[i]);
    std::printf(
        "\n    evaluations: %d psi, %d psi+gradient; max sigma %.3g, max sigma_qp %.3g, "
        "max |y| %.3g; inner limit hits %d\n",
        s.inner.objective_evaluations, s.inner.gradient_evaluations, s.max_sigma,
        s.max_sigma_penalty, s.max_abs_multiplier, s.inner_limit_hits);
  }
  return as_expected;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gpgstack solver demo: PANOC + L-BFGS inside an augmented Lagrangian, on "
      "problems with known solutions"};
  std::vector<std::string> names;
  bool list = false, verbose = false;
  app.add_option("-p,--problem", names, "problem(s) to solve (default: all)");
  app.add_flag("-l,--list", list, "list the problems and exit");
  app.add_flag("-v,--verbose", verbose, "print the solution and evaluation counts");
  CLI11_PARSE(app, argc, argv);

  if (list) {
    for (const auto& e : test_problems::catalogue())
      std::printf("%-17s %s\n", e.name.c_str(), e.description.c_str());
    return 0;
  }
  if (names.empty()) names = test_problems::catalogue_names();
  std::vector<test_problems::CatalogueEntry> entries;
  try {
    for (const std::string& name : names) entries.push_back(test_problems::catalogue_entry(name));
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "error: %s\n", ex.what());
    return 2;
  }
  try {
    print_header();
    bool all_ok = true;
    for (test_problems::CatalogueEntry& e : entries) all_ok &= solve_and_print(e, verbose);
    return all_ok ? 0 : 1;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "error: %s\n", ex.what());
    return 2;
  }
}
