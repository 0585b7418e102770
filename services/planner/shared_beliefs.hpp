#pragma once
// What each cycle's solve believes of the other autonomous cars and shares of
// this one: the vehicle-to-vehicle link (service::SharedParametersLink: this car's
// own parameters out, the others' valid values in), and the test option that
// changes one of this car's own parameters at a given cycle (a new version is
// shared at once). Logs which versions a cycle solves with when they change.
#include "planner_config.hpp"
#include "planner_core.hpp"
#include "planner_counters.hpp"
#include "solve_worker.hpp"

#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/shared_parameters_link.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace gpgstack::planner {

class SharedBeliefs {
 public:
  /// Throws std::invalid_argument for a change_parameter that is not the car's.
  SharedBeliefs(const PlannerConfig& config, transport::Participant& participant,
                const PlannerCore& core, const sharing::ParameterBounds& bounds,
                const service::Clock& clock, spdlog::logger& log);

  /// Lockstep (wait_for_shared): waits for every other car's parameters before
  /// the first cycle; a timeout is counted in `counters`.
  void wait_for_all(const service::StopFlag& stop, PlannerCounters& counters);
  /// Takes what arrived and sends this car's values when they are due.
  void poll();
  /// Fills the job's shared values valid now and the own change of `cycle`.
  void prepare(std::uint64_t cycle, SolveJob& job);
  /// The link, or nullptr with sharing off.
  const service::SharedParametersLink* link() const { return link_ ? &*link_ : nullptr; }
  void report(service::TelemetryFigures& figures) const;

 private:
  const PlannerConfig& config_;
  const PlannerCore& core_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  std::optional<service::SharedParametersLink> link_;
  std::vector<double> own_theta_;              // θ with this car's own values
  std::vector<std::uint64_t> version_in_use_;  // per vehicle: shared version the last job used
  int change_index_ = -1;                      // θ index of change_parameter
};

}  // namespace gpgstack::planner
