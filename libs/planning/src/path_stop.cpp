#include "gpgstack/planning/path_stop.hpp"

#include "gpgstack/game/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::planning {

PathStop::PathStop(int max_stages) {
  if (max_stages <= 0) return;  // no path: the safe stop's, which allocates nothing
  arc_.reserve(static_cast<std::size_t>(max_stages) + 1);
  steering_.reserve(static_cast<std::size_t>(max_stages));
}

void PathStop::set_path(const double* states, std::size_t state_stride, const double* steering,
                        std::size_t steering_stride, int stages, double ts) {
  if (stages < 0) throw std::invalid_argument("path stop: " + std::to_string(stages) + " stages");
  arc_.clear();
  steering_.clear();
  progress_ = 0.0;
  steers_ = steering != nullptr;
  if (stages == 0) return;
  arc_.push_back(0.0);
  for (int k = 0; k < stages; ++k) {
    const double v0 = states[static_cast<std::size_t>(k) * state_stride + 3];
    const double v1 = states[static_cast<std::size_t>(k + 1) * state_stride + 3];
    if (!std::isfinite(v0) || !std::isfinite(v1))
      throw std::invalid_argument("path stop: the path's speed at stage " + std::to_string(k) +
                                  " is not finite");
    // A path driven backwards has no arc ahead of a braking car: it ends there.
    arc_.push_back(arc_.back() + std::max(0.0, 0.5 * ts * (v0 + v1)));
    steering_.push_back(steers_ ? steering[static_cast<std::size_t>(k) * steering_stride] : 0.0);
  }
}

void PathStop::clear_path() {
  arc_.clear();
  steering_.clear();
  steers_ = false;
  progress_ = 0.0;
}

Eigen::Vector2d PathStop::input(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x,
                                const SafeStopOptions& options) const {
  Eigen::Vector2d u = safe_stop_input(vehicle, ts, x, options);
  if (!steers_ || arc_.size() < 2 || game::input_size(vehicle.dynamics) < 2) return u;
  // The arc this step covers under the braking deceleration: v·ts + a·ts²/2, or
  // the rest of the stop when the car stands before the step ends. Its steering
  // is the path's averaged over that arc, weighted by length (a kinematic
  // bicycle's turn over an arc is nearly linear in its steering), so a step that
  // straddles two of the plan's stages turns as the plan does over the same arc;
  // what lies past the path's end is steered as the safe stop steers.
  const double v = std::max(x[3], 0.0);
  const double a = u[0] - vehicle.dynamics_parameters.friction * v;
  double covered = v * ts + 0.5 * a * ts * ts;
  if (a < 0.0 && v + a * ts < 0.0) covered = v * v / (-2.0 * a);
  const double begin = progress_, end = progress_ + std::max(covered, 0.0);
  if (begin >= arc_.back()) return u;  // past the path: the safe stop's steering
  const auto first = static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), begin) -
                                              arc_.begin() - 1);
  if (end - begin < 1e-9) {
    u[1] = steering_[std::min(first, steering_.size() - 1)];
  } else {
    double sum = 0.0;
    for (std::size_t k = first; k < steering_.size() && arc_[k] < end; ++k)
      sum += steering_[k] * (std::min(end, arc_[k + 1]) - std::max(begin, arc_[k]));
    if (end > arc_.back()) sum += u[1] * (end - arc_.back());
    u[1] = sum / (end - begin);
  }
  u[1] = std::clamp(u[1], vehicle.input_lower[1], vehicle.input_upper[1]);
  return u;
}

void PathStop::advance(double v_before, double v_after, double ts) {
  progress_ += std::max(0.0, 0.5 * ts * (v_before + v_after));
}

void path_stop_plan(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x0, int horizon,
                    const SafeStopOptions& options, PathStop& stop, std::vector<double>& inputs,
                    std::vector<double>& states) {
  if (horizon < 1) throw std::invalid_argument("braking plan: horizon must be >= 1");
  if (!x0.allFinite()) throw std::invalid_argument("braking plan: the initial state is not finite");
  const int m = game::input_size(vehicle.dynamics);
  inputs.assign(2 * static_cast<std::size_t>(horizon), 0.0);
  states.resize(4 * (static_cast<std::size_t>(horizon) + 1));
  Eigen::Vector4d x = x0;
  for (int i = 0; i < 4; ++i) states[i] = x[i];
  for (int k = 0; k < horizon; ++k) {
    const Eigen::Vector2d u = stop.input(vehicle, ts, x, options);
    for (int i = 0; i < m; ++i) inputs[2 * static_cast<std::size_t>(k) + i] = u[i];
    const double v_before = x[3];
    x = game::rk4_step<double>(vehicle.dynamics, vehicle.dynamics_parameters, ts, x, u.data());
    if (x[3] < 0.0 && x0[3] >= 0.0) x[3] = 0.0;  // RK4's overshoot of a full stop
    stop.advance(v_before, x[3], ts);
    for (int i = 0; i < 4; ++i) states[4 * (static_cast<std::size_t>(k) + 1) + i] = x[i];
  }
}

}  // namespace gpgstack::planning
