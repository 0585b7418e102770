#include "gpgstack/planning/safe_stop.hpp"

#include "gpgstack/planning/path_stop.hpp"

#include <algorithm>

namespace gpgstack::planning {

Eigen::Vector2d safe_stop_input(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x,
                                const SafeStopOptions& options) {
  const int m = game::input_size(vehicle.dynamics);
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  if (m >= 1) {
    const double stop = -x[3] / ts + vehicle.dynamics_parameters.friction * x[3];
    u[0] = std::clamp(stop, vehicle.input_lower[0], std::max(vehicle.input_lower[0], 0.0));
    u[0] = std::min(u[0], vehicle.input_upper[0]);
  }
  if (m >= 2)
    u[1] = std::clamp(-options.heading_gain * x[2], vehicle.input_lower[1], vehicle.input_upper[1]);
  return u;
}

void safe_stop_plan(const game::Vehicle& vehicle, double ts, const Eigen::Vector4d& x0, int horizon,
                    const SafeStopOptions& options, std::vector<double>& inputs,
                    std::vector<double>& states) {
  PathStop none;  // no path to keep to: each step's input is safe_stop_input's
  path_stop_plan(vehicle, ts, x0, horizon, options, none, inputs, states);
}

}  // namespace gpgstack::planning
