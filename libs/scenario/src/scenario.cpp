#include "gpgstack/scenario/scenario.hpp"

#include <algorithm>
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

bool Scenario::is_autonomous_player(int vehicle) const {
  return vehicle >= 0 && vehicle < static_cast<int>(game.vehicles.size()) &&
         game.vehicles[vehicle].role == game::VehicleRole::Autonomous &&
         std::find(game.players.begin(), game.players.end(), vehicle) != game.players.end();
}

int Scenario::autonomous_player(const std::string& name_or_id) const {
  int v = game.vehicle_index(name_or_id);
  if (v < 0 && !name_or_id.empty() && name_or_id.size() < 4 &&
      std::all_of(name_or_id.begin(), name_or_id.end(),
                  [](char c) { return c >= '0' && c <= '9'; }))
    v = std::stoi(name_or_id);
  if (is_autonomous_player(v)) return v;
  std::string autonomous;
  for (std::size_t i = 0; i < game.vehicles.size(); ++i)
    if (is_autonomous_player(static_cast<int>(i)))
      autonomous += (autonomous.empty() ? "'" : ", '") + game.vehicles[i].name + "' (" +
                    std::to_string(i) + ")";
  throw std::invalid_argument(
      "vehicle '" + name_or_id + "' is not an autonomous player of scenario '" + name +
      "' (its autonomous vehicles: " + (autonomous.empty() ? "none" : autonomous) + ")");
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

std::vector<double> Scenario::beliefs_of(int vehicle, const std::string& belief,
                                         const std::string& unshared) const {
  if (!is_autonomous_player(vehicle))
    throw std::invalid_argument("vehicle " + std::to_string(vehicle) +
                                " is not an autonomous player of scenario '" + name + "'");
  std::vector<double> theta = with_human_behaviour(belief);
  if (unshared.empty()) return theta;
  bool found = false;
  for (const Behaviour& b : behaviours) {
    if (b.name != unshared || b.vehicle == vehicle || !is_autonomous_player(b.vehicle)) continue;
    theta = with_behaviour(std::move(theta), b);
    found = true;
  }
  if (!found)
    throw std::invalid_argument("no other autonomous car of scenario '" + name +
                                "' defines the behaviour '" + unshared + "' (unshared_belief)");
  return theta;
}

std::vector<int> Scenario::learned_for(int vehicle, const std::vector<int>& unshared) const {
  std::vector<int> out = learning ? learning->problem.learned : std::vector<int>{};
  for (int idx : learned_when_unshared) {
    const int owner = game.parameters[static_cast<std::size_t>(idx)].vehicle;
    if (owner != vehicle && std::find(unshared.begin(), unshared.end(), owner) != unshared.end())
      out.push_back(idx);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace gpgstack::scenario
