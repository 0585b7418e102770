#pragma once
// Braking along a plan's path: the contingency of a car whose plans stop coming.
// It has applied its last plan for GameDefinition::fallback_stages stages; from
// there it brakes as the safe stop does (safe_stop_input's deceleration) but keeps
// to the path the plan would have driven, steering at each step as the plan
// steers over the arc that step covers (the plan's steering as a function of arc
// length, averaged over the step's arc). A kinematic bicycle's path depends on its
// steering along the arc, not on its speed, so the braking car covers the first
// metres of the plan's path, which the game kept the margin away from every
// stationary obstacle at and between its samples, and stops on it. Past the path's
// end the car steers back to the lane heading, as the safe stop does.
//
// Before, the contingency steered back to the lane heading at once: from the
// middle of a lane change that turned the car back toward the obstacle it was
// passing, and the independent check refused the plans that merged. On
// merging-two-autonomous.yaml with the side guide, red's plans failed their tail
// by 0.17–0.45 m against white from step 29, red braked to a stop half way between
// the lanes and merged in 4 of 8 runs; braking along the path, every plan passes
// and red merges in 8 of 8.
//
// One rule for everyone who needs it: the independent check's braking tail
// (PlanChecker), a refused plan's fallbacks (car::Car), the planner's fallback plans and the
// car's controller all brake with this class, so what is checked is what the car
// does.
//
//   PathStop stop(horizon);
//   stop.set_path(states, 4, steering, 2, stages, ts);   // the plan from its stage F
//   for (x = state at stage F; x[3] > 0;) {
//     u = stop.input(car, ts, x, {});  x_next = step(x, u);
//     stop.advance(x[3], x_next[3], ts);  x = x_next;
//   }
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace gpgstack::planning {

class PathStop {
 public:
  /// Reserves room for paths of up to max_stages stages: set_path allocates
  /// nothing within it.
  explicit PathStop(int max_stages = 0);

  /// The path: the vehicle's states at the plan's samples, stages + 1 of them
  /// (px, py, ψ, v at states[i·state_stride …]), and its steering per stage
  /// (steering[k·steering_stride]; nullptr for a vehicle that does not steer).
  /// Its arc lengths come from the speeds (trapezoid per step of ts). Starts at
  /// the path's beginning. stages 0: no path, only the safe stop. Throws
  /// std::invalid_argument for negative stages or non-finite states.
  void set_path(const double* states, std::size_t state_stride, const double* steering,
                std::size_t steering_stride, int stages, double ts);
  /// No path: input() is the safe stop's.
  void clear_path();

  /// The input at state x for the next step of ts: the safe stop's deceleration,
  /// and the path's steering averaged over the arc that step covers (the safe
  /// stop's steering past the path's end, or without a path).
  Eigen::Vector2d input(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x,
                        const SafeStopOptions& options) const;
  /// After a step of ts from speed v_before to v_after: the car is further along.
  void advance(double v_before, double v_after, double ts);

  /// How far along the path the car is, m.
  double progress() const { return progress_; }
  /// The path's length, m.
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }

 private:
  std::vector<double> arc_;       // arc length at each sample, from 0
  std::vector<double> steering_;  // per stage
  bool steers_ = false;
  double progress_ = 0.0;
};

/// Fills `inputs` (horizon × 2, stage-major, zero-padded past the model's inputs)
/// and `states` ((horizon + 1) × 4) with the car braking from x0 along `stop`'s
/// path (from its beginning; stop is left at the end of the braking), as
/// safe_stop_plan does for the safe stop. Allocates nothing once the vectors have
/// their size. Throws std::invalid_argument for a non-finite x0 or horizon < 1.
void path_stop_plan(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x0, int horizon,
                    const SafeStopOptions& options, PathStop& stop, std::vector<double>& inputs,
                    std::vector<double>& states);

}  // namespace gpgstack::planning
