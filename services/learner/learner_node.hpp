#pragma once
// The learner service of one autonomous car: observes world states (the inputs
// every vehicle applied are in VehicleState.last_input) and runs the online
// update of the human drivers' parameters exactly as the one-process closed loop
// does (simulation::ShadowBeliefLearner), publishing every cycle's estimate on the
// estimates topic (reliable, transient local: a restarted planner gets the last
// one at once). An update that fails or is not finite keeps the previous estimate
// and says so. Owns its endpoints; all work is on its own thread.
#include "learner_config.hpp"

#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/shared_parameters_link.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/simulation/shadow_belief_learner.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace gpgstack::learner {

struct LearnerCounters {
  std::uint64_t observed = 0, updates = 0, kept = 0, invalid_states = 0, gaps = 0, repeated = 0;
  std::uint64_t learned_set_changes = 0, shared_timeouts = 0;
  std::uint64_t published = 0;
  std::uint64_t new_runs =
      0;  ///< a lower cycle stamped later: perception restarted  ///< estimates of a new cycle written (resends not counted)
  double last_update_ms = 0, max_update_ms = 0, last_residual = 0;
};

class LearnerNode {
 public:
  LearnerNode(const LearnerConfig& config, const scenario::Scenario& scenario,
              transport::Participant& participant, const service::Clock& clock, spdlog::logger& log,
              const sharing::ParameterBounds& bounds = {});
  void run(const service::StopFlag& stop);
  const LearnerCounters& counters() const { return counters_; }
  /// Every figure it reported to telemetry, as of its last report.
  const service::TelemetryFigures& figures() const { return figures_; }

 private:
  void observe(const messages::WorldState& world);
  /// Before a shadow solve: the shared values valid now and this car's own into
  /// θ, and the learned set for the cars that share nothing valid.
  void refresh_beliefs();
  void report();

  LearnerConfig config_;
  const scenario::Scenario& scenario_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  simulation::ShadowBeliefLearner learner_;
  transport::Subscriber<messages::WorldState> states_;
  transport::Publisher<messages::ParameterEstimates> estimates_;
  transport::Publisher<messages::Telemetry> telemetry_;
  service::TelemetryFigures figures_;
  std::optional<service::SharedParametersLink> sharing_;
  std::vector<int> unshared_;  // the other cars without valid shared values
  std::vector<double> theta_;  // scratch
  messages::ParameterEstimates estimate_;
  LearnerCounters counters_;
  std::optional<std::uint64_t> last_cycle_;
  std::int64_t last_stamp_ns_ = 0;  ///< of the state of last_cycle_
};

}  // namespace gpgstack::learner
