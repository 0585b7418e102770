#include "gpgstack/simulation/closed_loop.hpp"

#include "gpgstack/simulation/traffic_simulation.hpp"

#include <chrono>
#include <limits>
#include <memory>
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

RunResult run_closed_loop(const scenario::Scenario& scenario, const RunCase& run,
                          const ClosedLoopOptions& options,
                          const std::vector<BeliefLearner*>& learners) {
  using Clock = std::chrono::steady_clock;
  const game::GameDefinition& def = scenario.game;
  // The world: the humans plan with the true parameters of everyone. An empty
  // behaviour name: the file's parameters (a scene without humans).
  TrafficSimulation world(
      scenario, run.human_behaviour,
      {.planner = options.planner, .distance_substeps = options.distance_substeps});
  const std::vector<double> belief0 =
      run.belief.empty() ? def.parameter_values() : scenario.with_human_behaviour(run.belief);

  // The autonomous cars plan with their belief of the humans (and the true
  // parameters of each other: they share them).
  std::vector<int> autonomous;  // indices into players
  for (std::size_t p = 0; p < def.players.size(); ++p)
    if (def.vehicles[def.players[p]].role == game::VehicleRole::Autonomous)
      autonomous.push_back(static_cast<int>(p));
  if (run.learning && autonomous.empty())
    throw std::invalid_argument("a learning run needs an autonomous vehicle");
  if (run.learning && learners.size() != autonomous.size())
    throw std::invalid_argument("a learning run needs one learner per autonomous vehicle (" +
                                std::to_string(autonomous.size()) + "), got " +
                                std::to_string(learners.size()));
  for (BeliefLearner* l : learners)
    if (run.learning && l == nullptr) throw std::invalid_argument("a learner is missing");
  car::CarOptions car_options = car::default_car_options(def);
  car_options.acceptance = options.acceptance.value_or(car::default_acceptance(def));
  std::vector<std::unique_ptr<car::Car>> cars;  // autonomous order
  for (int p : autonomous)
    cars.push_back(std::make_unique<car::Car>(def, def.players[static_cast<std::size_t>(p)],
                                              belief0, options.planner, car_options));

  // Every player's planner: a human's in the world, an autonomous car's in its car.
  std::vector<planning::GpgPlanner*> planner_of(def.players.size());
  for (std::size_t p = 0; p < planner_of.size(); ++p)
    planner_of[p] = world.human_planner(static_cast<int>(p));
  for (std::size_t a = 0; a < cars.size(); ++a)
    planner_of[static_cast<std::size_t>(autonomous[a])] = &cars[a]->planner();

  RunResult result;
  result.run = run;
  result.autonomous_players = autonomous;
  const std::size_t players = def.players.size();
  std::vector<Eigen::Vector2d> car_inputs(cars.size(), Eigen::Vector2d::Zero());
  for (int t = 0; !world.finished(); ++t) {
    StepRecord rec;
    rec.step = t;
    rec.states = world.states();
    for (const auto& c : cars) rec.beliefs.push_back(c->planner().parameters());
    world.plan_humans();
    rec.solves.resize(players);
    rec.solve_seconds.resize(players);
    rec.outcomes.assign(players, car::PlanOutcome::Applied);  // humans apply their plans
    for (std::size_t p = 0; p < players; ++p)
      if (const planning::GpgPlanner* human = world.human_planner(static_cast<int>(p))) {
        rec.solves[p] = human->stats();
        rec.solve_seconds[p] = world.human_solve_seconds(static_cast<int>(p));
      }
    for (std::size_t a = 0; a < cars.size(); ++a) {
      const auto p = static_cast<std::size_t>(autonomous[a]);
      const auto start = Clock::now();
      const car::SolvedPlan& solved = cars[a]->solve(rec.states, static_cast<std::uint64_t>(t), 0);
      rec.solve_seconds[p] = std::chrono::duration<double>(Clock::now() - start).count();
      rec.solves[p] = solved.stats;
      const car::CarDecision& d = cars[a]->decide(solved);
      car_inputs[a] = d.input;
      rec.outcomes[p] = d.outcome;
    }
    rec.metrics = world.advance(car_inputs);
    rec.inputs = world.last_inputs();
    if (options.record_plans) {
      rec.plans.resize(players);
      for (std::size_t p = 0; p < players; ++p)
        for (std::size_t v = 0; v < def.vehicles.size(); ++v)
          rec.plans[p].push_back(planner_of[p]->predicted_states(static_cast<int>(v)));
    }
    if (run.learning) {
      rec.learning_seconds.assign(autonomous.size(), 0.0);
      rec.learning_stats.resize(autonomous.size());
      for (std::size_t a = 0; a < autonomous.size(); ++a) {
        planning::GpgPlanner& planner = cars[a]->planner();
        const BeliefLearner::Observation obs{&rec.states, &rec.inputs, &planner};
        planner.set_parameters(learners[a]->update(obs, rec.learning_seconds[a]));
        if (const solver::AlmStats* stats = learners[a]->last_stats())
          rec.learning_stats[a] = *stats;
      }
    }
    if (options.on_step) options.on_step(rec);
    result.steps.push_back(std::move(rec));
  }
  const TrafficTotals& totals = world.totals();
  result.potential_shared_per_player = totals.potential_shared_per_player;
  result.potential_shared_once = totals.potential_shared_once;
  result.max_violation = totals.max_violation;
  result.min_distance = totals.min_distance;
  result.closest_pair = totals.closest_pair;
  result.closest_step = totals.closest_step;
  result.gate_counts.assign(players, car::CarCounts{});
  if (car_options.acceptance == car::PlanAcceptance::Checked)
    for (std::size_t a = 0; a < cars.size(); ++a)
      result.gate_counts[static_cast<std::size_t>(autonomous[a])] = cars[a]->counts();
  return result;
}

}  // namespace gpgstack::simulation
