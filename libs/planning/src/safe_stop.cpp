#include "gpgstack/planning/safe_stop.hpp"

#include <algorithm>
#include <stdexcept>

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
  if (horizon < 1) throw std::invalid_argument("safe stop: horizon must be >= 1");
  if (!x0.allFinite()) throw std::invalid_argument("safe stop: the initial state is not finite");
  const int m = game::input_size(vehicle.dynamics);
  inputs.assign(2 * static_cast<std::size_t>(horizon), 0.0);
  states.resize(4 * (static_cast<std::size_t>(horizon) + 1));
  Eigen::Vector4d x = x0;
  for (int i = 0; i < 4; ++i) states[i] = x[i];
  for (int k = 0; k < horizon; ++k) {
    const Eigen::Vector2d u = safe_stop_input(vehicle, ts, x, options);
    for (int i = 0; i < m; ++i) inputs[2 * static_cast<std::size_t>(k) + i] = u[i];
    x = game::rk4_step<double>(vehicle.dynamics, vehicle.dynamics_parameters, ts, x, u.data());
    if (x[3] < 0.0 && x0[3] >= 0.0) x[3] = 0.0;  // RK4's overshoot of a full stop
    for (int i = 0; i < 4; ++i) states[4 * (static_cast<std::size_t>(k) + 1) + i] = x[i];
  }
}

}  // namespace gpgstack::planning
