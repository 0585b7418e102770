#pragma once
// The planner service of one autonomous car: subscribes to world states and the
// learner's estimates, solves on its solve thread, and publishes a plan for every
// world state within the deadline: the solved plan, or the fallback (the last plan
// shifted, then a safe stop) when the solve is late, fails or is not finite. Owns
// its endpoints; all work is done on its own threads, none on DDS threads.
#include "planner_config.hpp"
#include "planner_core.hpp"
#include "publish_margin.hpp"
#include "solve_worker.hpp"

#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/shared_parameters_link.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <cstdint>
#include <memory>

namespace gpgstack::planner {

/// Every cycle's outcome, counted (published to telemetry).
struct PlannerCounters {
  std::uint64_t cycles = 0;           ///< world states answered
  std::uint64_t solved = 0;           ///< published the solved plan
  std::uint64_t shifted = 0;          ///< published the last plan shifted
  std::uint64_t safe_stops = 0;       ///< published a safe stop
  std::uint64_t late = 0;             ///< published after the deadline
  std::uint64_t deadline_misses = 0;  ///< the solve was not ready by the deadline
  std::uint64_t failed_solves = 0;    ///< ready but not usable (not converged, not finite)
  std::uint64_t injected_delays = 0;
  std::uint64_t invalid_states = 0;   ///< world states that are not the game's, or bad stamps
  std::uint64_t stale_states = 0;     ///< older than the last one answered
  std::uint64_t skipped_states = 0;   ///< dropped unanswered: a newer one was already queued
  std::uint64_t repeated_states = 0;  ///< the same cycle again: the plan is sent again
  std::uint64_t new_runs = 0;         ///< a lower cycle stamped later: perception restarted
  std::uint64_t state_timeouts = 0;   ///< no valid world state in time: safe stop published
  /// This car's learner's estimates that failed their checks (the solve's
  /// refusals included), and estimates on this car's topic that name another
  /// estimator (only this car's learner writes it).
  std::uint64_t estimates_refused = 0, estimate_timeouts = 0, estimates_wrong_sender = 0;
  std::uint64_t shared_timeouts = 0;  ///< lockstep: another car's parameters did not come in time
  double last_solve_ms = 0, max_solve_ms = 0, last_latency_ms = 0, max_latency_ms = 0;
  int last_iterations = 0;
};

class PlannerNode {
 public:
  /// `bounds`: the physical bounds of received shared parameters.
  PlannerNode(const PlannerConfig& config, const scenario::Scenario& scenario,
              transport::Participant& participant, const service::Clock& clock, spdlog::logger& log,
              const sharing::ParameterBounds& bounds = {});
  ~PlannerNode();
  PlannerNode(const PlannerNode&) = delete;
  PlannerNode& operator=(const PlannerNode&) = delete;

  /// Runs cycles until `stop` is requested; returns after the cycle in progress.
  void run(const service::StopFlag& stop);
  const PlannerCounters& counters() const { return counters_; }
  /// The sharing link, or nullptr with sharing off.
  const service::SharedParametersLink* sharing() const { return sharing_ ? &*sharing_ : nullptr; }
  /// The last plan published, or nullptr before the first.
  const messages::Plan* last_plan() const {
    return fallback_.has_plan() ? &fallback_.last() : nullptr;
  }

 private:
  void answer(const messages::WorldState& world, std::chrono::steady_clock::time_point arrival);
  /// Refuses (and counts) a state stamped too far from now or not the game's;
  /// converts it into `state` otherwise.
  bool check_world(const messages::WorldState& world, conversions::GameState& state);
  /// Takes the newest estimate of this car's learner into pending_estimates_; with
  /// wait_for_estimates,
  /// waits for that of `cycle`.
  void collect_estimates(std::uint64_t cycle, const service::StopFlag& stop);
  /// Empty for an estimate of this car's learner that may be applied, else why not:
  /// stamped ahead of this clock by more than max_stamp_skew, about this car itself
  /// or a vehicle that is no player of the game, the wrong parameter count, or a
  /// value outside the physical cost-weight bounds. Checked on arrival, so that a
  /// refused estimate never displaces the newest good one.
  std::string estimate_problem(const messages::ParameterEstimates& e) const;
  /// Publishes and counts; the lateness of plans that answer a world state is
  /// measured from the stamps.
  void publish(messages::Plan& plan, bool answers_a_state);
  void publish_safe_stop_for_missing_state();
  /// Before the first cycle (wait_for_shared): every other car's parameters in.
  void wait_for_shared(const service::StopFlag& stop);
  /// Fills job_.shared with the valid shared values and applies the own change of
  /// this cycle (change_cycle), logging which versions the cycle solves with.
  void prepare_beliefs(std::uint64_t cycle);
  void report();

  PlannerConfig config_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  PlannerCore core_;
  PlanFallback fallback_;
  /// The next job tells the core to forget the gate's applied plan (PlannerCore::
  /// forget_applied_plan): set when what was published left its lineage.
  bool forget_applied_plan_ = false;
  SolveWorker worker_;
  transport::Subscriber<messages::WorldState> states_;
  transport::Subscriber<messages::ParameterEstimates> estimates_;
  transport::Publisher<messages::Plan> plans_;
  transport::Publisher<messages::Telemetry> telemetry_;
  service::TelemetryFigures figures_;
  std::optional<service::SharedParametersLink> sharing_;
  std::vector<double> own_theta_;              // θ with this car's own values (the cycle thread's)
  std::vector<std::uint64_t> version_in_use_;  // per vehicle: shared version the last job used
  int change_index_ = -1;                      // θ index of change_parameter
  PlannerCounters counters_;
  SolveResult result_;
  messages::Plan resend_;  // a repeated state's answer, sent again (storage reused)
  SolveJob job_;           // filled by each cycle and handed to the worker (storage reused)
  std::optional<messages::ParameterEstimates> pending_estimates_;
  std::optional<std::int64_t> last_world_stamp_ns_;
  std::chrono::steady_clock::time_point last_world_arrival_{};
  PublishMargin publish_margin_;
  sharing::ParameterBounds bounds_;
  bool safe_stop_for_gap_ = false;
};

}  // namespace gpgstack::planner
