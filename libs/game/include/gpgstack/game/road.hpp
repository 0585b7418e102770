#pragma once
// A straight road along +x between two edges y = lower_edge and y = upper_edge,
// with lanes given by their centre lines y = lane_centres[i].
#include "gpgstack/game/geometry.hpp"

#include <array>
#include <vector>

namespace gpgstack::game {

struct Road {
  double lower_edge = -1.5;
  double upper_edge = 4.5;
  std::vector<double> lane_centres{0.0, 3.0};
};

/// Boundary constraints per vehicle and time step: two for each corner.
inline constexpr int kRoadConstraintsPerVehicle = 8;

/// For each corner c (FL, FR, RR, RL): c_y − lower_edge ≥ 0 and upper_edge − c_y ≥ 0,
/// with the heading given by its cosine c and sine sn.
template <class T>
std::array<T, kRoadConstraintsPerVehicle> road_boundary_constraints_from_heading(
    const T* x, const T& c, const T& sn, const VehicleShape& shape, const Road& road) {
  std::array<T, kRoadConstraintsPerVehicle> out;
  const auto corner = corners_from_heading(x[0], x[1], c, sn, shape);
  for (int i = 0; i < 4; ++i) {
    out[2 * i] = corner[i][1] - T(road.lower_edge);
    out[2 * i + 1] = T(road.upper_edge) - corner[i][1];
  }
  return out;
}

template <class T>
std::array<T, kRoadConstraintsPerVehicle> road_boundary_constraints(const T* x,
                                                                    const VehicleShape& shape,
                                                                    const Road& road) {
  using std::cos, std::sin;
  return road_boundary_constraints_from_heading(x, T(cos(x[2])), T(sin(x[2])), shape, road);
}

/// grad (px, py, ψ) += Σ_j w_j ∇h_j for h = road_boundary_constraints, in closed
/// form: a corner's y is py + a·sin ψ + b·cos ψ, so ∂y/∂py = 1 and
/// ∂y/∂ψ = a·cos ψ − b·sin ψ (px does not enter).
template <class T>
void add_road_constraint_gradient(const T& c, const T& sn, const VehicleShape& shape, const T* w,
                                  T* grad) {
  const double hw = 0.5 * shape.width;
  // (a, b) of FL, FR, RR, RL, as in corners_from_heading.
  const double a[4] = {shape.lf, shape.lf, -shape.lr, -shape.lr};
  const double b[4] = {hw, -hw, -hw, hw};
  for (int i = 0; i < 4; ++i) {
    const T net = w[2 * i] - w[2 * i + 1];  // lower bound +y, upper bound −y
    grad[1] += net;
    grad[2] += net * (T(a[i]) * c - T(b[i]) * sn);
  }
}

}  // namespace gpgstack::game
