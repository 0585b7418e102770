#pragma once
// The physical bounds a shared vehicle parameter must lie in
// (config/sharing/parameter_bounds.yaml). A value outside them is refused however
// well-formed the message is: a cost weight of 1e9 or a car 40 m long is a fault
// or an attack, never a car.
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"

#include <chrono>
#include <string>

namespace gpgstack::sharing {

struct Range {
  double min = 0.0, max = 0.0;
  bool contains(double v) const { return v >= min && v <= max; }
};

struct ParameterBounds {
  Range cost_weight{0.0, 1000.0};      ///< every entry of cost_weights
  Range collision_epsilon{1e-9, 1.0};  ///< m (ε, or the exact model's margin)
  Range road_margin{0.0, 5.0};         ///< m
  Range acceleration{-15.0, 15.0};     ///< m/s², both input bounds
  Range steering{-1.2, 1.2};           ///< rad, both input bounds
  Range length{0.5, 30.0};             ///< m
  Range width{0.3, 5.0};               ///< m
  /// Longest validity a sender may claim (valid_until_ns − stamp_ns).
  std::chrono::milliseconds max_validity{60000};
  /// Stamps further in the future than this (the sender's clock ahead) are refused.
  std::chrono::milliseconds max_future_stamp{5000};

  /// Empty when valid (ranges ordered), else what is wrong.
  std::string check() const;
  /// Empty when every value of `m` is within the bounds, else the first that is
  /// not, named ("cost_weights[2] = 1e+09 is outside [0, 1000]").
  std::string violation(const messages::VehicleParameters& m) const;
  /// The same for a learner's estimates: every estimated cost weight within
  /// `cost_weight` (a learner's box is far inside it; 1e9 is a fault or an attack),
  /// named ("estimates[0] (vehicle 1): parameters[2] = 1e+09 is outside [0, 1000]").
  std::string violation(const messages::ParameterEstimates& m) const;
};

/// Reads the bounds file; throws config::ConfigError "file:line: key: reason".
ParameterBounds load_parameter_bounds(const std::string& path);

}  // namespace gpgstack::sharing
