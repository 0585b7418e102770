#pragma once
// Where everything of a game lives in the solver's vectors: each player's inputs in
// u (player-major, stage by stage), then, with the separating-hyperplane collision
// model, the separators (φ, s) of every pair and stage (stage-major); the road
// constraints in g and the collision constraints in h (both stage-major).
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/solver/box.hpp"
#include "gpgstack/solver/problem.hpp"

#include <vector>

namespace gpgstack::game {

struct GameLayout {
  using Index = solver::Index;

  /// Validates the definition (player indices, input bounds, horizon, ts) and
  /// throws std::invalid_argument naming what is wrong.
  explicit GameLayout(const GameDefinition& def);

  int horizon = 0;
  solver::ProblemDimensions dims;
  std::vector<int> player_of_vehicle;  ///< −1 for obstacles
  std::vector<Index> input_offsets;    ///< per player
  std::vector<int> input_sizes;        ///< per player
  std::vector<int> road_vehicles;      ///< vehicles with road constraints, g's order
  int pairs = 0;
  /// Collision constraints per pair and stage: 10 (product form) or 8 (separator).
  int constraints_per_pair = 0;
  /// Separators per pair and stage: 0 (product form) or 2 (φ, s).
  int separator_variables = 0;
  /// Where the separators start in u: after every player's inputs.
  Index separator_offset = 0;
  /// The box of every problem posed on u (the GPG, and the completion of the
  /// learning problem): the players' input bounds over the horizon, in u's order,
  /// and (−∞, ∞) for the separators.
  solver::Box variable_box;

  bool is_player(int vehicle) const { return vehicle >= 0 && player_of_vehicle[vehicle] >= 0; }
  /// Index in u of player-vehicle v's input at stage k.
  Index input_index(int vehicle, int k) const {
    const int p = player_of_vehicle[vehicle];
    return input_offsets[p] + static_cast<Index>(k) * input_sizes[p];
  }
  Index road_index(int k, int r) const {
    return (static_cast<Index>(k) * static_cast<Index>(road_vehicles.size()) + r) *
           kRoadConstraintsPerVehicle;
  }
  Index collision_index(int k, int q) const {
    return (static_cast<Index>(k) * pairs + q) * constraints_per_pair;
  }
  /// Index in u of the separator (φ, s) of pair q at stage k (separator model only).
  Index separator_index(int k, int q) const {
    return separator_offset + (static_cast<Index>(k) * pairs + q) * separator_variables;
  }
};

}  // namespace gpgstack::game
