#include "gpgstack/scenario/scenario.hpp"

#include <stdexcept>

namespace gpgstack::scenario {

const Behaviour& Scenario::behaviour(int vehicle, const std::string& behaviour_name) const {
  std::string known;
  for (const Behaviour& b : behaviours) {
    if (b.vehicle != vehicle) continue;
    if (b.name == behaviour_name) return b;
    if (!known.empty()) known += ", ";
    known += b.name;
  }
  throw std::invalid_argument("scenario '" + name + "': vehicle '" + game.vehicles[vehicle].name +
                              "' has no behaviour '" + behaviour_name +
                              "' (it has: " + (known.empty() ? std::string("none") : known) + ")");
}

std::vector<double> Scenario::with_behaviour(std::vector<double> theta, const Behaviour& b) const {
  for (const auto& [idx, value] : b.values) theta[static_cast<std::size_t>(idx)] = value;
  return theta;
}

std::vector<double> Scenario::with_human_behaviour(const std::string& behaviour) const {
  std::vector<double> theta = game.parameter_values();
  bool found = false;
  for (std::size_t v = 0; v < game.vehicles.size(); ++v) {
    if (game.vehicles[v].role != game::VehicleRole::Human) continue;
    for (const Behaviour& b : behaviours)
      if (b.vehicle == static_cast<int>(v) && b.name == behaviour) {
        theta = with_behaviour(std::move(theta), b);
        found = true;
      }
  }
  if (!found)
    throw std::invalid_argument("scenario '" + name + "' defines no human behaviour '" + behaviour +
                                "'");
  return theta;
}

}  // namespace gpgstack::scenario
