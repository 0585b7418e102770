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

}  // namespace gpgstack::scenario
