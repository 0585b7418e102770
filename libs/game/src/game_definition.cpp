#include "gpgstack/game/game_definition.hpp"

namespace gpgstack::game {

std::vector<double> GameDefinition::parameter_values() const {
  std::vector<double> theta;
  theta.reserve(parameters.size());
  for (const Parameter& p : parameters) theta.push_back(p.value);
  return theta;
}

int GameDefinition::parameter_index(int vehicle, const std::string& name) const {
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].vehicle == vehicle && parameters[i].name == name) return static_cast<int>(i);
  return -1;
}

int GameDefinition::vehicle_index(const std::string& name) const {
  for (std::size_t i = 0; i < vehicles.size(); ++i)
    if (vehicles[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace gpgstack::game
