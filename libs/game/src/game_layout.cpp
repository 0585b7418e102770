#include "gpgstack/game/game_layout.hpp"

#include "gpgstack/game/obca.hpp"
#include "gpgstack/game/separating_hyperplane.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gpgstack::game {

GameLayout::GameLayout(const GameDefinition& def) : horizon(def.horizon) {
  const int nv = static_cast<int>(def.vehicles.size());
  if (def.horizon < 1) throw std::invalid_argument("game: horizon must be >= 1");
  if (!(def.ts > 0)) throw std::invalid_argument("game: sampling time ts must be > 0");
  player_of_vehicle.assign(nv, -1);
  Index n = 0;
  for (std::size_t p = 0; p < def.players.size(); ++p) {
    const int v = def.players[p];
    if (v < 0 || v >= nv) throw std::invalid_argument("game: player index out of range");
    player_of_vehicle[v] = static_cast<int>(p);
    const Vehicle& veh = def.vehicles[v];
    const int nu = input_size(veh.dynamics);
    if (static_cast<int>(veh.input_lower.size()) != nu ||
        static_cast<int>(veh.input_upper.size()) != nu)
      throw std::invalid_argument("game: vehicle '" + veh.name + "' needs " + std::to_string(nu) +
                                  " input bounds");
    input_offsets.push_back(n);
    input_sizes.push_back(nu);
    n += static_cast<Index>(nu) * def.horizon;
  }
  for (int v = 0; v < nv; ++v)
    if (def.vehicles[v].road_boundary) road_vehicles.push_back(v);
  for (const auto& [a, b] : def.collision_pairs)
    if (a < 0 || a >= nv || b < 0 || b >= nv || a == b)
      throw std::invalid_argument("game: invalid collision pair");
  pairs = static_cast<int>(def.collision_pairs.size());
  const CollisionModel model = def.collision.model;
  const bool separators = model != CollisionModel::ProductForm;
  constraints_per_pair = model == CollisionModel::SeparatingHyperplane
                             ? kSeparatorConstraintsPerPair
                         : model == CollisionModel::DualObca ? kObcaConstraintsPerPair
                                                             : kCollisionConstraintsPerPair;
  separator_variables = model == CollisionModel::SeparatingHyperplane ? kSeparatorVariables
                        : model == CollisionModel::DualObca           ? kObcaVariables
                                                                      : 0;
  separator_offset = n;
  n += static_cast<Index>(pairs) * separator_variables * def.horizon;
  if (separators && !(def.collision.margin >= 0 && std::isfinite(def.collision.margin)))
    throw std::invalid_argument("game: collision margin must be finite and >= 0");
  if (separators &&
      !(def.collision.tolerance_allowance >= 0 && std::isfinite(def.collision.tolerance_allowance)))
    throw std::invalid_argument("game: collision tolerance allowance must be finite and >= 0");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  variable_box = {solver::Vec::Constant(n, -kInf), solver::Vec::Constant(n, kInf)};
  // OBCA's duals are nonnegative.
  if (model == CollisionModel::DualObca)
    variable_box.lower.segment(separator_offset, n - separator_offset).setZero();
  for (std::size_t p = 0; p < def.players.size(); ++p) {
    const Vehicle& veh = def.vehicles[def.players[p]];
    for (int k = 0; k < def.horizon; ++k)
      for (int i = 0; i < input_sizes[p]; ++i) {
        const Index at = input_offsets[p] + static_cast<Index>(k) * input_sizes[p] + i;
        variable_box.lower[at] = veh.input_lower[i];
        variable_box.upper[at] = veh.input_upper[i];
      }
  }
  dims = {n, static_cast<Index>(road_vehicles.size()) * kRoadConstraintsPerVehicle * def.horizon,
          static_cast<Index>(pairs) * constraints_per_pair * def.horizon};
}

}  // namespace gpgstack::game
