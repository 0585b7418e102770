#include "gpgstack/simulation/traffic_simulation.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::simulation {

TrafficSimulation::TrafficSimulation(const scenario::Scenario& scenario,
                                     const std::string& human_behaviour,
                                     TrafficSimulationOptions options)
    : definition_(scenario.game),
      steps_(scenario.steps),
      theta_true_(human_behaviour.empty() ? scenario.game.parameter_values()
                                          : scenario.with_human_behaviour(human_behaviour)),
      distance_substeps_(options.distance_substeps),
      states_(scenario.initial_states) {
  if (distance_substeps_ < 1)
    throw std::invalid_argument("traffic simulation: distance_substeps " +
                                std::to_string(distance_substeps_) + " must be at least 1");
  human_of_player_.assign(definition_.players.size(), -1);
  for (std::size_t p = 0; p < definition_.players.size(); ++p) {
    const int v = definition_.players[p];
    if (definition_.vehicles[v].role == game::VehicleRole::Autonomous) {
      autonomous_.push_back(v);
    } else {
      human_of_player_[p] = static_cast<int>(humans_.size());
      humans_.emplace_back(definition_, theta_true_, options.planner);
      human_players_.push_back(static_cast<int>(p));
    }
  }
  human_seconds_.assign(humans_.size(), 0.0);
  // The closed loop's violation counts the road constraints of the first
  // autonomous player, as run_closed_loop does.
  violation_vehicle_ = autonomous_.empty() ? -1 : autonomous_.front();
  last_inputs_.assign(definition_.vehicles.size(), Eigen::Vector2d::Zero());
  inputs_ = last_inputs_;
}

void TrafficSimulation::plan_humans() {
  if (finished()) throw std::logic_error("traffic simulation: every step has been taken");
  for (std::size_t h = 0; h < humans_.size(); ++h) {
    const auto start = std::chrono::steady_clock::now();
    humans_[h].plan(states_);
    human_seconds_[h] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    inputs_[definition_.players[human_players_[h]]] = humans_[h].first_input(human_players_[h]);
  }
  humans_planned_ = true;
}

planning::GpgPlanner* TrafficSimulation::human_planner(int player) {
  const int h = human_of_player_.at(static_cast<std::size_t>(player));
  return h < 0 ? nullptr : &humans_[static_cast<std::size_t>(h)];
}

double TrafficSimulation::human_solve_seconds(int player) const {
  const int h = human_of_player_.at(static_cast<std::size_t>(player));
  return h < 0 ? 0.0 : human_seconds_[static_cast<std::size_t>(h)];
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
  std::array<int, 2> closest{-1, -1};
  metrics_.min_distance =
      min_distance_during_step(definition_, states_, inputs_, distance_substeps_, &closest);
  if (metrics_.min_distance < totals_.min_distance) {
    totals_.min_distance = metrics_.min_distance;
    totals_.closest_pair = closest;
    totals_.closest_step = step_;
  }
  for (std::size_t v = 0; v < definition_.vehicles.size(); ++v) {
    const game::Vehicle& veh = definition_.vehicles[v];
    states_[v] = game::rk4_step<double>(veh.dynamics, veh.dynamics_parameters, definition_.ts,
                                        states_[v], inputs_[v].data());
  }
  last_inputs_ = inputs_;
  totals_.potential_shared_per_player += metrics_.potential_shared_per_player;
  totals_.potential_shared_once += metrics_.potential_shared_once;
  totals_.max_violation = std::max(totals_.max_violation, metrics_.violation);
  ++step_;
  humans_planned_ = false;
  return metrics_;
}

}  // namespace gpgstack::simulation
