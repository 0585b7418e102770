// One online-learning update of the merging scenario, as the autonomous car makes
// it at the first step: red believes yellow stubborn, yellow is courteous. Each
// iteration solves the KKT learning problem from the same warm start, with the
// scenario's learning settings (ε = 1, δ = 1e-2, 0.1 s limit), and reports the
// solver's figures; a second case lifts the time limit to show the iterations the
// update needs to converge.
#include "gpgstack/learning/online_learner.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace gpgstack;

namespace {

void learning_update(benchmark::State& state) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
  const auto belief = s.with_behaviour(s.game.parameter_values(), s.behaviour(1, "stubborn"));
  const auto truth = s.with_behaviour(s.game.parameter_values(), s.behaviour(1, "courteous"));
  planning::GpgPlanner car(s.game, belief, {.solver = s.solver});
  planning::GpgPlanner human(s.game, truth, {.solver = s.solver});
  car.plan(s.initial_states);
  human.plan(s.initial_states);
  std::vector<Eigen::Vector2d> applied(s.initial_states.size(), Eigen::Vector2d::Zero());
  applied[0] = car.first_input(0);
  applied[1] = human.first_input(1);
  const learning::Observation o =
      learning::make_observation(car.problem(), car.solution(), applied);

  learning::OnlineLearnerOptions options = *s.learning;
  options.problem.observations = 1;
  options.fit_bound_multipliers = state.range(1) != 0;
  if (state.range(0) == 0) {  // no time limit: iterations to convergence
    options.solver.max_time = solver::Seconds(10.0);
    options.solver.inner.max_time = solver::Seconds(10.0);
  }
  learning::OnlineLearner learner(car.problem().shared_definition(), car.problem().shared_layout(),
                                  options);
  learning::OnlineLearner::Update update;
  for (auto _ : state) update = learner.observe(o, belief);
  if (!update.updated || !std::isfinite(update.theta[3]))
    state.SkipWithError("the learning update produced no finite estimate");
  state.counters["outer"] = update.stats.outer_iterations;
  state.counters["inner"] = update.stats.inner.iterations;
  state.counters["grad_evals"] = update.stats.inner.gradient_evaluations;
  state.counters["converged"] = update.stats.status == solver::SolverStatus::Converged;
  state.counters["headway"] = update.theta[3];
}

}  // namespace

// Args: (time limit as configured?, fit bound multipliers?)
BENCHMARK(learning_update)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
