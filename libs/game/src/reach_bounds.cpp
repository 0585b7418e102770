#include "gpgstack/game/reach_bounds.hpp"

#include "gpgstack/game/between_samples.hpp"
#include "gpgstack/game/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpgstack::game {
namespace {

void grow(ReachBox& box, const Point<double>& p) {
  box.x_lo = std::min(box.x_lo, p.x());
  box.x_hi = std::max(box.x_hi, p.x());
  box.y_lo = std::min(box.y_lo, p.y());
  box.y_hi = std::max(box.y_hi, p.y());
}

}  // namespace

ReachBox ReachBox::empty() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {inf, -inf, inf, -inf};
}

void include_pose(ReachBox& box, const Vehicle& vehicle, double px, double py, double psi) {
  for (const Point<double>& c : corners(px, py, psi, vehicle.shape)) grow(box, c);
}

ReachBox reachable_box(const Vehicle& vehicle, const Eigen::Vector4d& x0, double duration) {
  const double t = std::max(duration, 0.0);
  // ∫₀ᵀ (|v0| + A·t) dt: the speed bound integrated, the farthest the reference
  // point can get.
  const double reach =
      std::abs(x0[3]) * t + 0.5 * (speed_bound(vehicle, x0[3], t) - std::abs(x0[3])) * t;
  ReachBox box = ReachBox::empty();
  switch (vehicle.dynamics) {
    case DynamicsModel::Stationary: include_pose(box, vehicle, x0[0], x0[1], x0[2]); return box;
    case DynamicsModel::ConstantVelocity:
    case DynamicsModel::DoubleIntegrator: {
      // ψ is constant: the rectangle slides along its heading, either way (a
      // double integrator's speed can change sign).
      const double c = std::cos(x0[2]), s = std::sin(x0[2]);
      include_pose(box, vehicle, x0[0] - reach * c, x0[1] - reach * s, x0[2]);
      include_pose(box, vehicle, x0[0] + reach * c, x0[1] + reach * s, x0[2]);
      return box;
    }
    case DynamicsModel::KinematicBicycle: break;
  }
  // Any heading: the disc of the reference point's reach, widened by the
  // rectangle's largest corner distance.
  const VehicleShape& shape = vehicle.shape;
  const double radius = reach + std::hypot(std::max(shape.lf, shape.lr), 0.5 * shape.width);
  return {x0[0] - radius, x0[0] + radius, x0[1] - radius, x0[1] + radius};
}

double box_distance(const ReachBox& a, const ReachBox& b) {
  const double dx = std::max({0.0, a.x_lo - b.x_hi, b.x_lo - a.x_hi});
  const double dy = std::max({0.0, a.y_lo - b.y_hi, b.y_lo - a.y_hi});
  return std::hypot(dx, dy);
}

}  // namespace gpgstack::game
