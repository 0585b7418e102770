#include "gpgstack/simulation/closed_loop.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

namespace gpgstack::simulation {

std::string RunCase::label() const {
  return "human " + human_behaviour + ", belief " + belief + (learning ? ", learning" : ", fixed");
}

scenario::Scenario with_limit_mode(scenario::Scenario scenario, solver::LimitMode mode) {
  scenario.solver = solver::with_limit_mode(scenario.solver, mode);
  if (scenario.learning)
    scenario.learning->solver = solver::with_limit_mode(scenario.learning->solver, mode);
  return scenario;
}

PlanAcceptance default_plan_acceptance(const game::GameDefinition& def) {
  return planning::checks_plans_by_default(def) ? PlanAcceptance::Checked : PlanAcceptance::Always;
}

RunResult run_closed_loop(const scenario::Scenario& scenario, const RunCase& run,
                          const ClosedLoopOptions& options,
                          const std::vector<BeliefLearner*>& learners) {
  using Clock = std::chrono::steady_clock;
  const game::GameDefinition& def = scenario.game;
  // An empty behaviour name: the file's parameters (a scene without humans).
  const auto parameters_of = [&](const std::string& behaviour) {
    return behaviour.empty() ? def.parameter_values() : scenario.with_human_behaviour(behaviour);
  };
  const std::vector<double> theta_true = parameters_of(run.human_behaviour);
  const std::vector<double> belief0 = parameters_of(run.belief);

  // Autonomous players plan with their belief of the humans (and the true
  // parameters of each other: they share them); humans (as modelled) plan with the
  // true parameters of everyone.
  std::vector<planning::GpgPlanner> planners;
  std::vector<int> autonomous;  // indices into players
  for (std::size_t p = 0; p < def.players.size(); ++p) {
    const bool is_autonomous = def.vehicles[def.players[p]].role == game::VehicleRole::Autonomous;
    if (is_autonomous) autonomous.push_back(static_cast<int>(p));
    planners.emplace_back(def, is_autonomous ? belief0 : theta_true, options.planner);
  }
  if (run.learning && autonomous.empty())
    throw std::invalid_argument("a learning run needs an autonomous vehicle");
  if (run.learning && learners.size() != autonomous.size())
    throw std::invalid_argument("a learning run needs one learner per autonomous vehicle (" +
                                std::to_string(autonomous.size()) + "), got " +
                                std::to_string(learners.size()));
  for (BeliefLearner* l : learners)
    if (run.learning && l == nullptr) throw std::invalid_argument("a learner is missing");
  // Plan gates of the autonomous cars (none: they apply every plan).
  const PlanAcceptance acceptance = options.acceptance.value_or(default_plan_acceptance(def));
  std::vector<std::optional<planning::PlanGate>> gates(def.players.size());
  const planning::PlanGateOptions gate_options = planning::default_gate_options(def);
  if (acceptance == PlanAcceptance::Checked)
    for (int p : autonomous)
      gates[static_cast<std::size_t>(p)].emplace(def, def.players[p], gate_options);

  RunResult result;
  result.run = run;
  result.autonomous_players = autonomous;
  result.min_distance = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector4d> states = scenario.initial_states;
  std::vector<Eigen::Vector2d> inputs(def.vehicles.size(), Eigen::Vector2d::Zero());
  for (int t = 0; t < scenario.steps; ++t) {
    StepRecord rec;
    rec.step = t;
    rec.states = states;
    for (int p : autonomous)
      rec.beliefs.push_back(planners[static_cast<std::size_t>(p)].parameters());
    for (std::size_t p = 0; p < planners.size(); ++p) {
      const auto start = Clock::now();
      rec.solves.push_back(planners[p].plan(states));
      rec.solve_seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
      // Each vehicle applies the first input of its own plan; an autonomous car
      // with a gate only a plan that passes it.
      if (gates[p]) {
        const planning::PlanGateDecision& d = gates[p]->decide(planners[p], states);
        inputs[def.players[p]] = d.input;
        rec.outcomes.push_back(d.outcome);
      } else {
        inputs[def.players[p]] = planners[p].first_input(static_cast<int>(p));
        rec.outcomes.push_back(planning::PlanOutcome::Applied);
      }
    }
    rec.inputs = inputs;
    rec.metrics = step_metrics(def, theta_true, states, inputs,
                               autonomous.empty() ? -1 : def.players[autonomous.front()]);
    std::array<int, 2> closest{-1, -1};
    rec.metrics.min_distance =
        min_distance_during_step(def, states, inputs, options.distance_substeps, &closest);
    if (rec.metrics.min_distance < result.min_distance) {
      result.min_distance = rec.metrics.min_distance;
      result.closest_pair = closest;
      result.closest_step = t;
    }
    if (options.record_plans) {
      rec.plans.resize(planners.size());
      for (std::size_t p = 0; p < planners.size(); ++p)
        for (std::size_t v = 0; v < def.vehicles.size(); ++v)
          rec.plans[p].push_back(planners[p].predicted_states(static_cast<int>(v)));
    }
    if (run.learning) {
      rec.learning_seconds.assign(autonomous.size(), 0.0);
      rec.learning_stats.resize(autonomous.size());
      for (std::size_t a = 0; a < autonomous.size(); ++a) {
        planning::GpgPlanner& car = planners[static_cast<std::size_t>(autonomous[a])];
        const BeliefLearner::Observation obs{&states, &inputs, &car};
        car.set_parameters(learners[a]->update(obs, rec.learning_seconds[a]));
        if (const solver::AlmStats* stats = learners[a]->last_stats())
          rec.learning_stats[a] = *stats;
      }
    }
    for (std::size_t v = 0; v < def.vehicles.size(); ++v) {
      const game::Vehicle& veh = def.vehicles[v];
      states[v] = game::rk4_step<double>(veh.dynamics, veh.dynamics_parameters, def.ts, states[v],
                                         inputs[v].data());
    }
    result.potential_shared_per_player += rec.metrics.potential_shared_per_player;
    result.potential_shared_once += rec.metrics.potential_shared_once;
    result.max_violation = std::max(result.max_violation, rec.metrics.violation);
    if (options.on_step) options.on_step(rec);
    result.steps.push_back(std::move(rec));
  }
  for (const auto& gate : gates)
    result.gate_counts.push_back(gate ? gate->counts() : planning::PlanGateCounts{});
  return result;
}

}  // namespace gpgstack::simulation
