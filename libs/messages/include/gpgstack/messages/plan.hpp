#pragma once
// A vehicle's plan for one cycle (idl/plan.idl).
#include "gpgstack/names/name_table.hpp"

#include <cstdint>
#include <vector>

namespace gpgstack::messages {

enum class PlanStatus : std::uint8_t {
  Solved,           ///< this cycle's solve met its deadline
  FallbackShifted,  ///< the solve missed it: the previous plan shifted by one step
  Failed,           ///< no usable plan
  /// No solved plan is left to shift, or no valid world state arrived in time:
  /// brake within the input bounds and hold the lane.
  SafeStop,
};

inline constexpr names::NameTable kPlanStatusNames{
    std::pair{PlanStatus::Solved, std::string_view("solved")},
    std::pair{PlanStatus::FallbackShifted, std::string_view("fallback-shifted")},
    std::pair{PlanStatus::Failed, std::string_view("failed")},
    std::pair{PlanStatus::SafeStop, std::string_view("safe-stop")}};

inline const char* to_string(PlanStatus status) { return kPlanStatusNames.name(status).data(); }

/// Where a player's parameters in the planning car's game came from (the wire
/// encoding of idl/plan.idl ParameterSource: append only).
enum class ParameterSource : std::uint8_t {
  OwnConfig,        ///< the planning car itself: its own configuration
  Shared,           ///< another autonomous car's values, received vehicle-to-vehicle
  Learned,          ///< estimated online from what the vehicle did
  ScenarioDefault,  ///< the scenario's value or the configured belief, nothing better known
};

inline constexpr names::NameTable kParameterSourceNames{
    std::pair{ParameterSource::OwnConfig, std::string_view("own_config")},
    std::pair{ParameterSource::Shared, std::string_view("shared")},
    std::pair{ParameterSource::Learned, std::string_view("learned")},
    std::pair{ParameterSource::ScenarioDefault, std::string_view("scenario_default")}};

inline const char* to_string(ParameterSource source) {
  return kParameterSourceNames.name(source).data();
}

struct PredictedTrajectory {
  int vehicle_id = 0;
  std::vector<double> states;  ///< (horizon + 1) × 4: px, py, heading, speed per step
  ParameterSource parameter_source = ParameterSource::ScenarioDefault;
  double parameter_age_s = 0.0;  ///< s since those values were made (sent, estimated, loaded)
  bool operator==(const PredictedTrajectory&) const = default;
};

struct SolverFigures {
  double solve_time_ms = 0.0;
  int outer_iterations = 0;
  int inner_iterations = 0;
  double stationarity = 0.0;          ///< ε of the last inner solve
  double constraint_violation = 0.0;  ///< max of both constraint groups' δ
  double objective = 0.0;
  int solver_status = 0;  ///< solver::SolverStatus as a number
  bool operator==(const SolverFigures&) const = default;
};

struct Plan {
  int vehicle_id = 0;
  std::uint64_t cycle = 0;
  std::int64_t stamp_ns = 0;        ///< when the plan was published
  std::int64_t world_stamp_ns = 0;  ///< stamp of the world state it answers
  PlanStatus status = PlanStatus::Failed;
  /// Cycles since the last solved plan: 0 for a solved plan, k for a plan shifted
  /// k times, and for a safe stop the cycles since the last solved plan.
  std::uint32_t fallback_age = 0;
  int horizon = 0;             ///< N
  double step_time = 0.0;      ///< Ts, s
  std::vector<double> inputs;  ///< N × 2, stage-major
  std::vector<PredictedTrajectory> predictions;
  SolverFigures solver;
  bool operator==(const Plan&) const = default;
};

}  // namespace gpgstack::messages
