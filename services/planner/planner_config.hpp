#pragma once
// The planner service's parameters (config/services/planner.yaml). Each is
// declared once, in planner_parameters(): its key, command-line option, range and
// meaning; the struct only holds the values (defaults here).
#include "gpgstack/config/parameter_table.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <chrono>
#include <cstdint>
#include <string>

namespace gpgstack::planner {

struct PlannerConfig {
  std::string scenario = "../scenarios/merging.yaml";
  std::string vehicle = "red";
  std::string belief = "courteous";
  std::chrono::milliseconds deadline{200};
  std::chrono::milliseconds publish_margin{10};
  solver::LimitMode limits = solver::LimitMode::Realtime;
  bool wait_for_estimates = false;
  std::chrono::milliseconds estimate_timeout{10000};
  std::chrono::milliseconds state_timeout{500};
  std::chrono::milliseconds max_stamp_skew{5000};
  std::chrono::milliseconds max_estimate_age{2000};
  int telemetry_every = 5;
  std::chrono::milliseconds inject_solve_delay{0};
  int inject_every = 0;
  bool sharing = true;
  std::chrono::milliseconds sharing_validity{2000};
  std::chrono::milliseconds sharing_period{500};
  std::string parameter_bounds = "../sharing/parameter_bounds.yaml";
  std::string unshared_belief;
  bool wait_for_shared = false;
  std::chrono::milliseconds shared_timeout{10000};
  bool lock_memory = false;
  int realtime_priority = 0;
  int cpu = -1;
  /// Test and demo option (command line only, --change-own-parameter
  /// CYCLE:NAME=VALUE): at cycle `change_cycle` this car's own parameter
  /// `change_parameter` becomes `change_value` (a new version is shared at once).
  std::int64_t change_cycle = -1;
  std::string change_parameter;
  double change_value = 0.0;
};

/// Every parameter of the planner's config file, declared once.
const config::ParameterTable<PlannerConfig>& planner_parameters();

/// Empty when the values fit together, else what does not.
std::string check(const PlannerConfig& config);

/// Reads a planner config; throws config::ConfigError "file:line: key: reason".
PlannerConfig load_planner_config(const std::string& path);

}  // namespace gpgstack::planner
