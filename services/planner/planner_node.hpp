#pragma once
// The planner service of one autonomous car: subscribes to world states and its
// learner's estimates, solves on its solve thread, and publishes a plan for every
// world state within the deadline: what its car decides (car::Car: the solved
// plan, or its fallback), or the car's contingency when the solve is late. Owns
// its endpoints; all work is done on its own threads, none on DDS threads. The
// fallback rule is the car's, not the node's: the node keeps I/O, the deadline
// and the threads.
#include "estimate_inbox.hpp"
#include "planner_config.hpp"
#include "planner_core.hpp"
#include "planner_counters.hpp"
#include "publish_margin.hpp"
#include "shared_beliefs.hpp"
#include "solve_worker.hpp"
#include "world_state_intake.hpp"

#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <cstdint>
#include <optional>

namespace gpgstack::planner {

class PlannerNode {
 public:
  /// `bounds`: the physical bounds of received shared parameters and estimates.
  PlannerNode(const PlannerConfig& config, const scenario::Scenario& scenario,
              transport::Participant& participant, const service::Clock& clock, spdlog::logger& log,
              const sharing::ParameterBounds& bounds = {});
  ~PlannerNode();
  PlannerNode(const PlannerNode&) = delete;
  PlannerNode& operator=(const PlannerNode&) = delete;

  /// Runs cycles until `stop` is requested; returns after the cycle in progress.
  void run(const service::StopFlag& stop);
  const PlannerCounters& counters() const { return counters_; }
  /// Every figure it reported to telemetry, as of its last report.
  const service::TelemetryFigures& figures() const { return figures_; }
  /// The sharing link, or nullptr with sharing off.
  const service::SharedParametersLink* sharing() const { return beliefs_.link(); }
  /// The last plan published (what the car follows), or nullptr before the first.
  const messages::Plan* last_plan() const {
    const car::Contingency& c = core_.car().contingency();
    return c.has_plan() ? &c.plan() : nullptr;
  }

 private:
  void answer(const messages::WorldState& world, std::chrono::steady_clock::time_point arrival);
  /// Stamps and publishes the plan the car now follows, counts it and notifies
  /// it ("plan N OUTCOME WHY", service::Notifier: `why` the solved plan was not
  /// published, "none" when it was); the lateness of plans that answer a world
  /// state is measured from the stamps.
  void publish(bool answers_a_state, std::string_view why);
  void publish_safe_stop_for_missing_state();
  void report();

  PlannerConfig config_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  sharing::ParameterBounds bounds_;
  PlannerCore core_;
  SolveWorker worker_;
  transport::Subscriber<messages::WorldState> states_;
  transport::Subscriber<messages::ParameterEstimates> estimates_;
  transport::Publisher<messages::Plan> plans_;
  transport::Publisher<messages::Telemetry> telemetry_;
  service::TelemetryFigures figures_;
  PlannerCounters counters_;
  SharedBeliefs beliefs_;
  EstimateInbox inbox_;
  WorldStateIntake intake_;
  SolveResult result_;
  SolveJob job_;  // filled by each cycle and handed to the worker (storage reused)
  PublishMargin publish_margin_;
  bool safe_stop_for_gap_ = false;
};

}  // namespace gpgstack::planner
