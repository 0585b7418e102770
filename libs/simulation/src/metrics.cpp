#include "gpgstack/simulation/metrics.hpp"

#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/road.hpp"
#include "gpgstack/game/stage_cost.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace gpgstack::simulation
