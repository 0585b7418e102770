#include "gpgstack/game/between_samples.hpp"

#include <algorithm>
#include <cmath>

namespace gpgstack::game {
namespace {

// Largest |a| the vehicle can command (its first input, for the models with one).
double largest_acceleration_input(const Vehicle& v) {
  if (v.dynamics != DynamicsModel::KinematicBicycle &&
      v.dynamics != DynamicsModel::DoubleIntegrator)
    return 0.0;
  if (v.input_lower.empty() || v.input_upper.empty()) return 0.0;
  return std::max(std::abs(v.input_lower[0]), std::abs(v.input_upper[0]));
}

}  // namespace

double speed_bound(const Vehicle& vehicle, double v0, double duration) {
  return std::abs(v0) + largest_acceleration_input(vehicle) * std::max(duration, 0.0);
}

double body_point_acceleration_bound(const Vehicle& vehicle, double speed) {
  const DynamicsParameters& p = vehicle.dynamics_parameters;
  // |v̇| = |a − μv| ≤ A_input + μV.
  const double accel = largest_acceleration_input(vehicle) + std::abs(p.friction) * speed;
  switch (vehicle.dynamics) {
    case DynamicsModel::Stationary:
    case DynamicsModel::ConstantVelocity: return 0.0;
    case DynamicsModel::DoubleIntegrator: return accel;
    case DynamicsModel::KinematicBicycle: break;
  }
  const VehicleShape& s = vehicle.shape;
  const double radius = std::hypot(std::max(s.lf, s.lr), 0.5 * s.width);
  double steer = 0.0;
  if (vehicle.input_lower.size() > 1 && vehicle.input_upper.size() > 1)
    steer = std::min(std::max(std::abs(vehicle.input_lower[1]), std::abs(vehicle.input_upper[1])),
                     0.5 * M_PI - 1e-9);
  // β = atan(lr/(lf+lr)·tan δ) grows with |δ|.
  const double sin_beta = std::sin(std::atan(p.lr / (p.lf + p.lr) * std::tan(steer)));
  const double omega = speed * sin_beta / p.lr;
  return accel + speed * omega + (accel * sin_beta / p.lr + omega * omega) * radius;
}

double between_samples_swing(double acceleration, double ts) {
  return acceleration * ts * ts / 8.0;
}

}  // namespace gpgstack::game
