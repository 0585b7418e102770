// Google Benchmark of the PANOC + ALM solver on the catalogue's test problems.
// Each iteration is one cold solve from the catalogue's start point; counters give
// the solver's own figures so that time per inner iteration can be compared.
#include "gpgstack/solver/test_problems/catalogue.hpp"

#include <benchmark/benchmark.h>

using namespace gpgstack::solver;

namespace {

void solve_problem(benchmark::State& state, const std::string& name) {
  test_problems::CatalogueEntry e = test_problems::catalogue_entry(name);
  AlmSolver solver(e.options);
  AlmIterate it;
  AlmStats stats;
  for (auto _ : state) {
    state.PauseTiming();
    it.x = e.start;
    it.y.resize(0);
    it.sigma.resize(0);
    it.sigma_penalty.resize(0);
    state.ResumeTiming();
    stats = solver.solve(*e.problem, it);
    benchmark::DoNotOptimize(it.x.data());
  }
  if (stats.status != e.expected_status) {
    state.SkipWithError(("unexpected status " + std::string(to_string(stats.status))).c_str());
    return;
  }
  state.counters["outer"] = stats.outer_iterations;
  state.counters["inner"] = stats.inner.iterations;
  state.counters["grad_evals"] = stats.inner.gradient_evaluations;
  state.counters["objective"] = stats.objective;
}

const bool registered = [] {
  for (const std::string& name : test_problems::catalogue_names())
    benchmark::RegisterBenchmark(("solve/" + name).c_str(), solve_problem, name)
        ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
