#pragma once
// The plan a vehicle falls back to when it has no solved plan left to shift or no
// valid world state: brake as hard as its input bounds allow, without reversing,
// and steer back to the lane's heading (ψ = 0 in the road frame), within its
// steering bounds. The predicted states are the vehicle's own model rolled out
// under those inputs, so the plan is consistent with the dynamics.
#include "gpgstack/game/game_definition.hpp"

#include <Eigen/Core>

#include <vector>

namespace gpgstack::planning {

struct SafeStopOptions {
  /// δ = −gain·ψ, clipped to the steering bounds: turns the car back to the lane
  /// heading within a few steps at any speed of the scenarios (rad per rad).
  double heading_gain = 1.0;
};

/// The safe stop's input at state x, held over one step of ts: the deceleration
/// that brings the speed to 0 within the step (v̇ = a − μv), no harder than the
/// lower bound and never reversing; steering δ = −gain·ψ within its bounds. Zero
/// for the inputs the model does not have.
Eigen::Vector2d safe_stop_input(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x,
                                const SafeStopOptions& options);

/// Fills `inputs` (horizon × 2, stage-major, zero-padded past the model's inputs)
/// and `states` ((horizon + 1) × 4: x_0 … x_N) without allocating once they have
/// their size. Throws std::invalid_argument for a non-finite x0 or horizon < 1.
void safe_stop_plan(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x0, int horizon,
                    const SafeStopOptions& options, std::vector<double>& inputs,
                    std::vector<double>& states);

}  // namespace gpgstack::planning
