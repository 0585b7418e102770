#include "gpgstack/simulation/traffic_simulation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::simulation {

TrafficSimulation::TrafficSimulation(const scenario::Scenario& scenario,
                                     const std::string& human_behaviour,
                                     TrafficSimulationOptions options)
    : definition_(scenario.game),
      steps_(scenario.steps),
      theta_true_(scenario.with_human_behaviour(human_behaviour)),
      states_(scenario.initial_states) {
  for (std::size_t p = 0; p < definition_.players.size(); ++p) {
    const int v = definition_.players[p];
    if (definition_.vehicles[v].role == game::VehicleRole::Autonomous) {
      autonomous_.push_back(v);
    } else {
      humans_.emplace_back(definition_, theta_true_, options.planner);
      human_players_.push_back(static_cast<int>(p));
    }
  }
  // The closed loop's violation counts the road constraints of the first
  // autonomous player, as run_closed_loop does.
  violation_vehicle_ = autonomous_.empty() ? -1 : autonomous_.front();
  last_inputs_.assign(definition_.vehicles.size(), Eigen::Vector2d::Zero());
  inputs_ = last_inputs_;
}

void TrafficSimulation::plan_humans() {
  if (finished()) throw std::logic_error("traffic simulation: every step has been taken");
  for (std::size_t h = 0; h < humans_.size(); ++h) {
    humans_[h].plan(states_);
    inputs_[definition_.players[human_players_[h]]] = humans_[h].first_input(human_players_[h]);
  }
  humans_planned_ = true;
}

const StepMetrics& TrafficSimulation::advance(
    const std::vector<Eigen::Vector2d>& autonomous_inputs) {
  if (finished()) throw std::logic_error("traffic simulation: every step has been taken");
  if (!humans_planned_)
    throw std::logic_error("traffic simulation: advance() before plan_humans() at step " +
                           std::to_string(step_));
  if (autonomous_inputs.size() != autonomous_.size())
    throw std::invalid_argument("traffic simulation: " + std::to_string(autonomous_inputs.size()) +
                                " autonomous inputs given, the scenario has " +
                                std::to_string(autonomous_.size()) + " autonomous vehicles");
  for (std::size_t a = 0; a < autonomous_.size(); ++a) {
    if (!autonomous_inputs[a].allFinite())
      throw std::invalid_argument("traffic simulation: the input of vehicle " +
                                  definition_.vehicles[autonomous_[a]].name + " is not finite");
    inputs_[autonomous_[a]] = autonomous_inputs[a];
  }
  metrics_ = step_metrics(definition_, theta_true_, states_, inputs_, violation_vehicle_);
  metrics_.min_distance = min_distance_during_step(definition_, states_, inputs_, 8);
  for (std::size_t v = 0; v < definition_.vehicles.size(); ++v) {
    const game::Vehicle& veh = definition_.vehicles[v];
    states_[v] = game::rk4_step<double>(veh.dynamics, veh.dynamics_parameters, definition_.ts,
                                        states_[v], inputs_[v].data());
  }
  last_inputs_ = inputs_;
  totals_.potential_shared_per_player += metrics_.potential_shared_per_player;
  totals_.potential_shared_once += metrics_.potential_shared_once;
  totals_.max_violation = std::max(totals_.max_violation, metrics_.violation);
  totals_.min_distance = std::min(totals_.min_distance, metrics_.min_distance);
  ++step_;
  humans_planned_ = false;
  return metrics_;
}

}  // namespace gpgstack::simulation
