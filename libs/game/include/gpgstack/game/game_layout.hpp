#pragma once
// Where everything of a game lives in the solver's vectors: each player's inputs in
// u (player-major, stage by stage), the road constraints in g and the collision
// constraints in h (both stage-major).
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
  /// The players' input bounds over the horizon, in u's order: the box of every
  /// problem posed on u (the GPG, and the completion of the learning problem).
  solver::Box input_box;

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
    return (static_cast<Index>(k) * pairs + q) * kCollisionConstraintsPerPair;
  }
};

}  // namespace gpgstack::game
