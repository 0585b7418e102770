#pragma once
// Closed-loop metrics of the paper's experiment, evaluated at the actual states x_t
// and applied inputs u_t of a step (before the move).
#include "gpgstack/game/game_definition.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace gpgstack::simulation {

struct StepMetrics {
  /// Each player's true stage cost: private terms + shared terms.
  std::vector<double> player_costs;
  /// Σ player costs: the shared terms counted once per player (the authors' logger).
  double potential_shared_per_player = 0.0;
  /// Private terms + shared terms once: the potential function itself.
  double potential_shared_once = 0.0;
  /// Max over all collision pairs' constraints |g| (nose entries carry their scale)
  /// and over the road constraints of `vehicle` of max(0, −h).
  double violation = 0.0;
  /// Smallest exact distance between two vehicles' rectangles (negative: overlap)
  /// over the pairs of which one decides, at x_t and during the step that follows
  /// (min_distance_during_step).
  double min_distance = 0.0;
};

/// Smallest exact signed distance of every pair of which one vehicle decides,
/// from the states at the start of a step through the step under the held
/// inputs, at `substeps` RK4 sub-steps. Vehicle indices of the closest pair go to
/// closest (when not null).
double min_distance_during_step(const game::GameDefinition& def,
                                const std::vector<Eigen::Vector4d>& states,
                                const std::vector<Eigen::Vector2d>& inputs, int substeps,
                                std::array<int, 2>* closest = nullptr);

/// `theta_true` holds every player's true parameters; `violation_vehicle` is the
/// vehicle whose road constraints count (collision pairs always all count).
StepMetrics step_metrics(const game::GameDefinition& def, const std::vector<double>& theta_true,
                         const std::vector<Eigen::Vector4d>& states,
                         const std::vector<Eigen::Vector2d>& inputs, int violation_vehicle);

}  // namespace gpgstack::simulation
