#pragma once
// This car's learner's estimates as the planner takes them. The topic is this
// car's (its learner's alone under DDS Security), so an estimate naming another
// estimator is from the wrong sender. Each is checked on arrival (stamped too far
// ahead or too long ago, not the game's, outside the physical bounds), so that a
// refused estimate, or a flood of them from a faulty or hostile writer, never
// displaces the newest good one. Only the newest good one counts: the solve
// thread applies it with the next job. Lockstep learning runs wait for the
// estimate of the cycle about to be solved.
#include "planner_core.hpp"
#include "planner_counters.hpp"

#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/sharing/parameter_bounds.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <optional>
#include <string>

namespace gpgstack::planner {

struct EstimateInboxOptions {
  std::chrono::milliseconds max_stamp_skew{5000};     ///< PlannerConfig::max_stamp_skew
  std::chrono::milliseconds max_estimate_age{2000};   ///< PlannerConfig::max_estimate_age
  bool wait_for_estimates = false;                    ///< PlannerConfig::wait_for_estimates
  std::chrono::milliseconds estimate_timeout{10000};  ///< PlannerConfig::estimate_timeout
};

class EstimateInbox {
 public:
  /// Reads `reader` (the node's) for `core`'s car; counts into `counters`.
  EstimateInbox(transport::Subscriber<messages::ParameterEstimates>& reader,
                const PlannerCore& core, const sharing::ParameterBounds& bounds,
                EstimateInboxOptions options, const service::Clock& clock, spdlog::logger& log,
                PlannerCounters& counters);

  /// Takes every estimate that arrived; with wait_for_estimates, waits (until
  /// the timeout, or `stop`) for that of `cycle`.
  void collect(std::uint64_t cycle, const service::StopFlag& stop);
  /// The newest good estimate not handed on yet, for the next job (moved out).
  std::optional<messages::ParameterEstimates> take() { return std::exchange(pending_, {}); }

  /// Empty for an estimate that may be applied, else why not: stamped ahead of
  /// this clock by more than max_stamp_skew or longer ago than max_estimate_age,
  /// about this car itself or a vehicle that is no player of the game, the wrong
  /// parameter count, or a value outside the physical cost-weight bounds.
  std::string problem(const messages::ParameterEstimates& e) const;

 private:
  void keep(std::optional<messages::ParameterEstimates>& e);

  transport::Subscriber<messages::ParameterEstimates>& reader_;
  const PlannerCore& core_;
  const sharing::ParameterBounds& bounds_;
  EstimateInboxOptions options_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  PlannerCounters& counters_;
  std::optional<messages::ParameterEstimates> pending_;
};

}  // namespace gpgstack::planner
