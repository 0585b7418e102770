#include "gpgstack/simulation/metrics.hpp"

#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/road.hpp"
#include "gpgstack/game/separation.hpp"
#include "gpgstack/game/stage_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpgstack::simulation {

StepMetrics step_metrics(const game::GameDefinition& def, const std::vector<double>& theta_true,
                         const std::vector<Eigen::Vector4d>& states,
                         const std::vector<Eigen::Vector2d>& inputs, int violation_vehicle) {
  StepMetrics m;
  auto state = [&](int v) { return states[v].data(); };
  auto input = [&](int v) { return inputs[v].data(); };
  for (std::size_t p = 0; p < def.players.size(); ++p) {
    m.player_costs.push_back(
        game::stage_cost<double>(def, theta_true, state, input, static_cast<int>(p)));
    m.potential_shared_per_player += m.player_costs.back();
  }
  m.potential_shared_once = game::stage_cost<double>(def, theta_true, state, input, -1);

  for (const auto& [a, b] : def.collision_pairs)
    for (double g : game::pair_collision_constraints<double>(
             states[a].data(), def.vehicles[a].shape, states[b].data(), def.vehicles[b].shape,
             def.collision))
      m.violation = std::max(m.violation, std::abs(g));
  if (violation_vehicle >= 0 && def.vehicles[violation_vehicle].road_boundary)
    for (double h : game::road_boundary_constraints<double>(
             states[violation_vehicle].data(), def.vehicles[violation_vehicle].shape, def.road))
      m.violation = std::max(m.violation, std::max(0.0, -h));
  return m;
}

double min_distance_during_step(const game::GameDefinition& def,
                                const std::vector<Eigen::Vector4d>& states,
                                const std::vector<Eigen::Vector2d>& inputs, int substeps,
                                std::array<int, 2>* closest) {
  const int nv = static_cast<int>(def.vehicles.size());
  const std::vector<std::array<int, 2>> pairs = def.pairs_with_a_player();
  std::vector<Eigen::Vector4d> x = states;
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= substeps; ++s) {
    if (s > 0)
      for (int v = 0; v < nv; ++v) {
        const game::Vehicle& veh = def.vehicles[static_cast<std::size_t>(v)];
        x[v] = game::rk4_step<double>(veh.dynamics, veh.dynamics_parameters, def.ts / substeps,
                                      x[v], inputs[v].data());
      }
    for (const auto& [a, b] : pairs) {
      const double d =
          game::signed_distance(game::corners(x[a][0], x[a][1], x[a][2], def.vehicles[a].shape),
                                game::corners(x[b][0], x[b][1], x[b][2], def.vehicles[b].shape));
      if (d < best) {
        best = d;
        if (closest != nullptr) *closest = {a, b};
      }
    }
  }
  return best;
}

}  // namespace gpgstack::simulation
