#pragma once
// An autonomous car's current estimates of the human drivers' cost parameters
// (idl/parameter_estimates.idl).
#include <cstdint>
#include <vector>

namespace gpgstack::messages {

struct ParameterEstimate {
  int vehicle_id = 0;              ///< the human driver the estimate is about
  std::vector<double> parameters;  ///< θ of that player, the full vector
  std::vector<int> learned;        ///< indices into parameters that are estimated
  bool operator==(const ParameterEstimate&) const = default;
};

struct LearnerFigures {
  double solve_time_ms = 0.0;
  int outer_iterations = 0;
  int inner_iterations = 0;
  double residual = 0.0;  ///< ‖∇_u L‖ of the newest observation at the result
  int solver_status = 0;
  bool operator==(const LearnerFigures&) const = default;
};

struct ParameterEstimates {
  int estimator_id = 0;
  std::uint64_t cycle = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t world_stamp_ns = 0;  ///< the observation the update used
  std::vector<ParameterEstimate> estimates;
  LearnerFigures learner;
  bool operator==(const ParameterEstimates&) const = default;
};

}  // namespace gpgstack::messages
