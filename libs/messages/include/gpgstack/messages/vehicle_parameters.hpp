#pragma once
// What an autonomous car shares about itself with other autonomous cars
// (idl/vehicle_parameters.idl).
#include <cstdint>
#include <vector>

namespace gpgstack::messages {

struct InputBounds {
  double accel_min = 0.0;  ///< m/s²
  double accel_max = 0.0;
  double steer_min = 0.0;  ///< rad
  double steer_max = 0.0;
  bool operator==(const InputBounds&) const = default;
};

struct VehicleParameters {
  int vehicle_id = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t valid_until_ns = 0;   ///< receivers ignore the values after this time
  std::uint64_t version = 0;         ///< grows with every change; receivers refuse older ones
  std::vector<double> cost_weights;  ///< θ of the vehicle, in the scenario's order
  double collision_epsilon = 0.0;    ///< ε of the product-form collision constraints
  double road_margin = 0.0;          ///< m
  InputBounds input_bounds;
  double length = 0.0;  ///< m
  double width = 0.0;   ///< m
  bool operator==(const VehicleParameters&) const = default;
};

}  // namespace gpgstack::messages
