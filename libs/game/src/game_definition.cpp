#include "gpgstack/game/game_definition.hpp"

#include <algorithm>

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

std::vector<std::array<int, 2>> GameDefinition::pairs_with_a_player() const {
  const auto decides = [&](int v) {
    return std::find(players.begin(), players.end(), v) != players.end();
  };
  std::vector<std::array<int, 2>> out;
  const int nv = static_cast<int>(vehicles.size());
  for (int a = 0; a < nv; ++a)
    for (int b = a + 1; b < nv; ++b)
      if (decides(a) || decides(b)) out.push_back({a, b});
  return out;
}

}  // namespace gpgstack::game
