#include "gpgstack/sharing/own_parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gpgstack::sharing {
namespace {

double collision_parameter(const game::GameDefinition& def) {
  return def.collision.model == game::CollisionModel::ProductForm ? def.collision.epsilon
                                                                  : def.collision.margin;
}

messages::InputBounds input_bounds(const game::Vehicle& v) {
  messages::InputBounds b;
  if (!v.input_lower.empty()) {
    b.accel_min = v.input_lower[0];
    b.accel_max = v.input_upper[0];
  }
  if (v.input_lower.size() > 1) {
    b.steer_min = v.input_lower[1];
    b.steer_max = v.input_upper[1];
  }
  return b;
}

}  // namespace

messages::VehicleParameters own_parameters(const game::GameDefinition& def, int vehicle,
                                           const std::vector<double>& theta) {
  if (vehicle < 0 || vehicle >= static_cast<int>(def.vehicles.size()) ||
      theta.size() != def.parameters.size())
    throw std::invalid_argument("own_parameters: no vehicle " + std::to_string(vehicle) +
                                " or a θ of the wrong size");
  const game::Vehicle& v = def.vehicles[static_cast<std::size_t>(vehicle)];
  messages::VehicleParameters m;
  m.vehicle_id = vehicle;
  for (std::size_t i = 0; i < def.parameters.size(); ++i)
    if (def.parameters[i].vehicle == vehicle) m.cost_weights.push_back(theta[i]);
  m.collision_epsilon = collision_parameter(def);
  m.road_margin = 0.0;
  m.input_bounds = input_bounds(v);
  m.length = v.shape.lr + v.shape.lf;
  m.width = v.shape.width;
  return m;
}

std::string game_mismatch(const game::GameDefinition& def, const messages::VehicleParameters& m) {
  const int id = m.vehicle_id;
  if (id < 0 || id >= static_cast<int>(def.vehicles.size()))
    return "vehicle " + std::to_string(id) + " is not in the game";
  const game::Vehicle& v = def.vehicles[static_cast<std::size_t>(id)];
  if (v.role != game::VehicleRole::Autonomous)
    return "vehicle " + std::to_string(id) + " ('" + v.name + "') is not an autonomous car";
  const messages::VehicleParameters mine = own_parameters(def, id, def.parameter_values());
  std::ostringstream o;
  auto differs = [&](const char* what, double theirs, double ours) {
    if (std::abs(theirs - ours) <= 1e-9) return false;
    o << what << " = " << theirs << " differs from the game's " << ours << " for '" << v.name
      << "'";
    return true;
  };
  if (m.cost_weights.size() != mine.cost_weights.size()) {
    o << m.cost_weights.size() << " cost weights, '" << v.name << "' has "
      << mine.cost_weights.size() << " parameters";
    return o.str();
  }
  const messages::InputBounds& a = m.input_bounds;
  const messages::InputBounds& b = mine.input_bounds;
  if (differs("collision_epsilon", m.collision_epsilon, mine.collision_epsilon) ||
      differs("road_margin", m.road_margin, mine.road_margin) ||
      differs("input_bounds.accel_min", a.accel_min, b.accel_min) ||
      differs("input_bounds.accel_max", a.accel_max, b.accel_max) ||
      differs("input_bounds.steer_min", a.steer_min, b.steer_min) ||
      differs("input_bounds.steer_max", a.steer_max, b.steer_max) ||
      differs("length", m.length, mine.length) || differs("width", m.width, mine.width))
    return o.str();
  return {};
}

bool write_cost_weights(const game::GameDefinition& def, const messages::VehicleParameters& m,
                        std::vector<double>& theta) {
  bool changed = false;
  std::size_t k = 0;
  for (std::size_t i = 0; i < def.parameters.size() && k < m.cost_weights.size(); ++i)
    if (def.parameters[i].vehicle == m.vehicle_id) {
      changed = changed || theta[i] != m.cost_weights[k];
      theta[i] = m.cost_weights[k++];
    }
  return changed;
}

}  // namespace gpgstack::sharing
