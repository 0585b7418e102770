// Cost of one evaluation of the merging GPG: f, g, h (one forward simulation) and
// ∇f + J_gᵀy + J_hᵀv (one adjoint sweep), for horizons N = 5 … 60 (it should grow
// linearly in N). The scene is the initial one with red cutting in over yellow, so
// some collision constraints are active.
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <benchmark/benchmark.h>

using namespace gpgstack;

namespace {

scenario::Scenario scenario_with_horizon(int horizon) {
  scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
  s.game.horizon = horizon;
  return s;
}

struct Fixture {
  explicit Fixture(int horizon) : scenario(scenario_with_horizon(horizon)), problem(scenario.game) {
    std::vector<Eigen::Vector4d> states = scenario.initial_states;
    states[0] = Eigen::Vector4d(2.0, 1.8, -0.15, 5.0);
    problem.set_initial_states(states);
    const solver::ProblemDimensions d = problem.dimensions();
    u = solver::Vec::Zero(d.n);
    for (solver::Index i = 0; i < d.n; i += 2) u[i] = 0.3;  // some accelerations
    g.resize(d.m);
    h.resize(d.p);
    y = solver::Vec::Constant(d.m, -0.1);
    v = solver::Vec::Constant(d.p, 0.5);
    grad.resize(d.n);
    work.resize(d.n);
  }
  scenario::Scenario scenario;
  game::GpgProblem problem;
  solver::Vec u, g, h, y, v, grad, work;
};

void forward(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    f.u[0] += 1e-12;  // a new point each time: no cached simulation
    benchmark::DoNotOptimize(f.problem.eval_f_g_h(f.u, f.g, f.h));
  }
  const auto active = (f.h.array() != 0).count();
  if (active == 0 || !f.h.allFinite())
    state.SkipWithError("the scene should have active, finite collision constraints");
  state.counters["active_h"] = static_cast<double>(active);
}

void forward_and_adjoint(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    f.u[0] += 1e-12;
    benchmark::DoNotOptimize(f.problem.eval_f_g_h(f.u, f.g, f.h));
    f.problem.eval_grad_lagrangian(f.u, f.y, f.v, f.grad, f.work);
    benchmark::DoNotOptimize(f.grad.data());
  }
  if (!f.grad.allFinite() || f.grad.isZero()) state.SkipWithError("gradient is not finite or zero");
}

}  // namespace

BENCHMARK(forward)->Arg(5)->Arg(15)->Arg(30)->Arg(60)->Unit(benchmark::kMicrosecond);
BENCHMARK(forward_and_adjoint)->Arg(5)->Arg(15)->Arg(30)->Arg(60)->Unit(benchmark::kMicrosecond);
