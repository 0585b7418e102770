// Cost of one evaluation of the exact collision model on the queue scale family
// (config/scenarios/queue/queue-<P>.yaml, P = 2 … 8 players: red merging into a
// queue of P − 1 humans, 8 m apart, plus the two obstacles) with every pair of
// vehicles listed, as a user who lists them all would: f, g, h and the adjoint
// sweep at the scene's initial states. The pairs that cannot come within their
// margins over the horizon (reach_bounds.hpp) carry no constraint, so the cost
// should grow with the interacting pairs (counter `interacting`), not with all
// pairs (`pairs`); `time_per_interacting_pair` is the time per evaluation over them.
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/scenario/exact_variant.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace gpgstack;

namespace {

scenario::Scenario exact_queue(int players) {
  return scenario::exact_variant(scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) +
                                                         "/scenarios/queue/queue-" +
                                                         std::to_string(players) + ".yaml"));
}

void exact_queue_evaluation(benchmark::State& state) {
  const scenario::Scenario s = exact_queue(static_cast<int>(state.range(0)));
  game::GpgProblem problem(s.game);
  problem.set_initial_states(s.initial_states);
  const solver::ProblemDimensions d = problem.dimensions();
  solver::Vec u = solver::Vec::Zero(d.n), g(d.m), h(d.p), grad(d.n), work(d.n);
  problem.initialize_separators(u);
  const solver::Vec y = solver::Vec::Constant(d.m, -0.1), v = solver::Vec::Constant(d.p, 0.5);
  for (auto _ : state) {
    u[0] += 1e-12;  // a new point each time: no cached simulation
    benchmark::DoNotOptimize(problem.eval_f_g_h(u, g, h));
    problem.eval_grad_lagrangian(u, y, v, grad, work);
    benchmark::DoNotOptimize(grad.data());
  }
  int interacting = 0;
  for (int q = 0; q < problem.layout().pairs; ++q)
    interacting += problem.evaluator().pair_interacts(q) ? 1 : 0;
  if (interacting == 0 || !grad.allFinite())
    state.SkipWithError("the scene should have interacting pairs and a finite gradient");
  state.counters["pairs"] = static_cast<double>(problem.layout().pairs);
  state.counters["interacting"] = static_cast<double>(interacting);
  state.counters["time_per_interacting_pair"] = benchmark::Counter(
      static_cast<double>(interacting),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(exact_queue_evaluation)->DenseRange(2, 8)->Unit(benchmark::kMicrosecond);
