#pragma once
// The planner service's parameters (config/services/planner.yaml), each a key of
// the file and a command-line override of the same name.
#include "gpgstack/solver/alm_solver.hpp"

#include <chrono>
#include <cstdint>
#include <string>

namespace gpgstack::planner {

struct PlannerConfig {
  /// The scenario file, relative to the config file.
  std::string scenario = "../scenarios/merging.yaml";
  /// The autonomous vehicle this process plans for: its name or id in the scenario.
  std::string vehicle = "red";
  /// The human behaviour the car believes in until the first estimate arrives.
  std::string belief = "courteous";
  /// A plan must be published within this time of its world state's stamp.
  std::chrono::milliseconds deadline{200};
  /// Time kept back from the deadline for conversion and publishing; the solve's
  /// budget is deadline − (age of the state on arrival) − margin. The planner
  /// measures the real cost and uses the larger of the two.
  std::chrono::milliseconds publish_margin{10};
  /// realtime: the solver's wall-clock caps apply and a late solve is replaced by
  /// the fallback; deterministic: no wall-clock cap and no fallback, the same plans
  /// on any machine (lockstep runs; lateness is still counted).
  solver::LimitMode limits = solver::LimitMode::Realtime;
  /// Wait for the learner's estimate of each cycle before solving it (lockstep
  /// learning runs); otherwise the newest estimate is used.
  bool wait_for_estimates = false;
  std::chrono::milliseconds estimate_timeout{10000};
  /// With no valid world state for this long after the last one, publish a safe
  /// stop (realtime only; lockstep runs wait for perception). 2.5 cycles of the
  /// scenes' 200 ms: one lost state is the shifted plan's to cover (at 400 ms the
  /// timeout raced the next state and braked the car for half of the single
  /// losses of a lossy link); two in a row brake.
  std::chrono::milliseconds state_timeout{500};
  /// World states stamped further than this from the planner's stamp clock, in
  /// the past or the future, are refused (a clock that jumped, a replayed file).
  std::chrono::milliseconds max_stamp_skew{5000};
  /// Estimates of this car's learner stamped longer ago than this are refused
  /// on arrival (the learner sends one per world state, within a cycle: 2 s is
  /// ten cycles). One already in use stays until a newer one comes: a learner
  /// that stopped leaves its last estimate, which beats the initial belief.
  std::chrono::milliseconds max_estimate_age{2000};
  /// Figures to telemetry every this many cycles.
  int telemetry_every = 5;
  /// Test and demo option: sleep this long inside every `inject_every`-th solve
  /// (cycles k·every − 1), after the solver returns, so that the solve is late in
  /// a way the deadline logic cannot tell from a slow solver.
  std::chrono::milliseconds inject_solve_delay{0};
  int inject_every = 0;
  /// Vehicle-to-vehicle sharing: publish this car's own parameters on its
  /// shared-parameters topic and use the other autonomous cars' as known.
  bool sharing = true;
  /// How long a receiver may use the parameters sent, and how often they are
  /// sent again (each time with a new validity).
  std::chrono::milliseconds sharing_validity{2000};
  std::chrono::milliseconds sharing_period{500};
  /// The physical bounds received parameters must lie in (relative to the config file).
  std::string parameter_bounds = "../sharing/parameter_bounds.yaml";
  /// What the car believes of another autonomous car while it shares nothing
  /// valid: that car's behaviour of this name (empty: the scenario's values).
  std::string unshared_belief;
  /// Lockstep runs: before the first cycle, wait up to shared_timeout for every
  /// other autonomous car's parameters (so that cycle 0 already uses them).
  bool wait_for_shared = false;
  std::chrono::milliseconds shared_timeout{10000};
  /// Test and demo option: at cycle `change_cycle` this car's own parameter
  /// `change_parameter` becomes `change_value` (a new version is shared at once).
  std::int64_t change_cycle = -1;
  std::string change_parameter;
  double change_value = 0.0;
  bool lock_memory = false;
  int realtime_priority = 0;  ///< SCHED_FIFO priority; 0: normal scheduling
  int cpu = -1;               ///< pin the cycle and solve threads to this CPU; −1: any
};

/// Empty when the values fit together, else what does not.
std::string check(const PlannerConfig& config);

/// Reads a planner config; throws config::ConfigError "file:line: key: reason".
PlannerConfig load_planner_config(const std::string& path);

}  // namespace gpgstack::planner
