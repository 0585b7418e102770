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

/// For each corner c (FL, FR, RR, RL): c_y − lower_edge ≥ 0 and upper_edge − c_y ≥ 0.
template <class T>
std::array<T, kRoadConstraintsPerVehicle> road_boundary_constraints(const T* x,
                                                                    const VehicleShape& shape,
                                                                    const Road& road) {
  std::array<T, kRoadConstraintsPerVehicle> out;
  const auto c = corners(x[0], x[1], x[2], shape);
  for (int i = 0; i < 4; ++i) {
    out[2 * i] = c[i][1] - T(road.lower_edge);
    out[2 * i + 1] = T(road.upper_edge) - c[i][1];
  }
  return out;
}

}  // namespace gpgstack::game
