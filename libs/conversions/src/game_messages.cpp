#include "gpgstack/conversions/game_messages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::conversions {

// The two enums are kept in the same order, but the mapping goes by meaning so
// that a reordering of either cannot silently swap roles.
messages::VehicleRole to_message(game::VehicleRole role) {
  switch (role) {
    case game::VehicleRole::Human: return messages::VehicleRole::Human;
    case game::VehicleRole::Autonomous: return messages::VehicleRole::Autonomous;
    case game::VehicleRole::Obstacle: return messages::VehicleRole::Obstacle;
  }
  throw std::invalid_argument("game::VehicleRole " + std::to_string(static_cast<int>(role)) +
                              " is not a role");
}

game::VehicleRole from_message(messages::VehicleRole role) {
  switch (role) {
    case messages::VehicleRole::Human: return game::VehicleRole::Human;
    case messages::VehicleRole::Autonomous: return game::VehicleRole::Autonomous;
    case messages::VehicleRole::Obstacle: return game::VehicleRole::Obstacle;
  }
  throw std::invalid_argument("messages::VehicleRole " + std::to_string(static_cast<int>(role)) +
                              " is not a role");
}

messages::WorldState to_world_state(const game::GameDefinition& def, const GameState& state,
                                    std::uint64_t cycle, std::int64_t stamp_ns) {
  const std::size_t nv = def.vehicles.size();
  if (state.states.size() != nv || state.last_inputs.size() != nv)
    throw std::invalid_argument("world state: " + std::to_string(state.states.size()) +
                                " states and " + std::to_string(state.last_inputs.size()) +
                                " inputs given for " + std::to_string(nv) + " vehicles");
  messages::WorldState w;
  w.cycle = cycle;
  w.stamp_ns = stamp_ns;
  w.vehicles.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const game::Vehicle& veh = def.vehicles[v];
    messages::VehicleState& out = w.vehicles[v];
    out.id = static_cast<int>(v);
    out.role = to_message(veh.role);
    out.px = state.states[v][0];
    out.py = state.states[v][1];
    out.heading = state.states[v][2];
    out.speed = state.states[v][3];
    out.length = veh.shape.lr + veh.shape.lf;
    out.width = veh.shape.width;
    out.last_input = {state.last_inputs[v][0], state.last_inputs[v][1]};
  }
  return w;
}

GameState from_world_state(const game::GameDefinition& def, const messages::WorldState& world) {
  GameState out;
  from_world_state(def, world, out);
  return out;
}

void from_world_state(const game::GameDefinition& def, const messages::WorldState& world,
                      GameState& out) {
  const std::size_t nv = def.vehicles.size();
  out.states.assign(nv, Eigen::Vector4d::Zero());
  out.last_inputs.assign(nv, Eigen::Vector2d::Zero());
  // Which vehicles were seen, without allocating: a bit per vehicle of the game.
  if (nv > 64)
    throw std::invalid_argument("world state: the game has " + std::to_string(nv) +
                                " vehicles, at most 64 are supported");
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < world.vehicles.size(); ++i) {
    const messages::VehicleState& s = world.vehicles[i];
    // The message names the vehicle; built only when something is wrong.
    const auto where = [&] {
      return "world state: vehicles[" + std::to_string(i) + "] (id " + std::to_string(s.id) + ")";
    };
    if (s.id < 0 || static_cast<std::size_t>(s.id) >= nv)
      throw std::invalid_argument(where() + ": the game has no such vehicle (ids 0 to " +
                                  std::to_string(nv - 1) + ")");
    const auto v = static_cast<std::size_t>(s.id);
    const game::Vehicle& veh = def.vehicles[v];
    if (seen & (std::uint64_t{1} << v)) throw std::invalid_argument(where() + ": given twice");
    seen |= std::uint64_t{1} << v;
    if (from_message(s.role) != veh.role)
      throw std::invalid_argument(where() + ": role " + to_string(s.role) + ", the game's '" +
                                  veh.name + "' is " +
                                  std::string(game::kVehicleRoleNames.name(veh.role)));
    const double length = veh.shape.lr + veh.shape.lf;
    // Sizes are what the game's constraints are built on: a perception that sees
    // another vehicle than the game's must not be planned around silently. Written
    // as "not within" so that a NaN size is refused too.
    if (!(std::abs(s.length - length) <= 1e-6 * length) ||
        !(std::abs(s.width - veh.shape.width) <= 1e-6 * veh.shape.width))
      throw std::invalid_argument(where() + ": size " + std::to_string(s.length) + " x " +
                                  std::to_string(s.width) + " m, the game's '" + veh.name +
                                  "' is " + std::to_string(length) + " x " +
                                  std::to_string(veh.shape.width) + " m");
    out.states[v] = {s.px, s.py, s.heading, s.speed};
    out.last_inputs[v] = {s.last_input[0], s.last_input[1]};
    if (!out.states[v].allFinite() || !out.last_inputs[v].allFinite())
      throw std::invalid_argument(where() + ": not finite");
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (!(seen & (std::uint64_t{1} << v)))
      throw std::invalid_argument("world state: vehicle " + std::to_string(v) + " ('" +
                                  def.vehicles[v].name + "') is missing");
}

std::vector<double> plan_inputs(const game::GameLayout& layout, int vehicle, const solver::Vec& u) {
  std::vector<double> out;
  plan_inputs(layout, vehicle, u, out);
  return out;
}

void plan_inputs(const game::GameLayout& layout, int vehicle, const solver::Vec& u,
                 std::vector<double>& out) {
  if (!layout.is_player(vehicle))
    throw std::invalid_argument("plan: vehicle " + std::to_string(vehicle) + " is not a player");
  if (u.size() != layout.dims.n)
    throw std::invalid_argument("plan: " + std::to_string(u.size()) + " inputs, the game has " +
                                std::to_string(layout.dims.n));
  const int nu = layout.input_sizes[static_cast<std::size_t>(layout.player_of_vehicle[vehicle])];
  out.assign(static_cast<std::size_t>(layout.horizon) * 2, 0.0);
  for (int k = 0; k < layout.horizon; ++k)
    for (int i = 0; i < nu; ++i)
      out[static_cast<std::size_t>(2 * k + i)] = u[layout.input_index(vehicle, k) + i];
}

Eigen::Vector2d first_input(const messages::Plan& plan) {
  if (plan.inputs.size() < 2)
    throw std::invalid_argument("plan: " + std::to_string(plan.inputs.size()) +
                                " inputs, a first stage needs 2");
  return {plan.inputs[0], plan.inputs[1]};
}

messages::SolverFigures solver_figures(const solver::AlmStats& stats) {
  messages::SolverFigures f;
  f.solve_time_ms = stats.elapsed.count() * 1e3;
  f.outer_iterations = stats.outer_iterations;
  f.inner_iterations = stats.inner.iterations;
  f.stationarity = stats.epsilon;
  f.constraint_violation = std::max(stats.delta, stats.delta_penalty);
  f.objective = stats.objective;
  f.solver_status = static_cast<int>(stats.status);
  return f;
}

}  // namespace gpgstack::conversions
