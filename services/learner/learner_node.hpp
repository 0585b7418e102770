#pragma once
// The learner service of one autonomous car: observes world states (the inputs
// every vehicle applied are in VehicleState.last_input) and runs the online
// update of the human drivers' parameters exactly as the one-process closed loop
// does (simulation::ShadowBeliefLearner), publishing every cycle's estimate on the
// estimates topic (reliable, transient local: a restarted planner gets the last
// one at once). An update that fails or is not finite keeps the previous estimate
// and says so. Owns its endpoints; all work is on its own thread.
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/simulation/shadow_belief_learner.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <string>

namespace gpgstack::learner {

struct LearnerConfig {
  std::string scenario = "../scenarios/merging.yaml";  ///< relative to the config file
  std::string vehicle = "red";       ///< the autonomous car whose beliefs are learned
  std::string belief = "courteous";  ///< the car's initial belief of the humans
  /// deterministic drops the wall-clock caps of the learner's and the shadow's solvers.
  solver::LimitMode limits = solver::LimitMode::Realtime;
};

/// Reads a learner config; throws config::ConfigError "file:line: key: reason".
LearnerConfig load_learner_config(const std::string& path);

struct LearnerCounters {
  std::uint64_t observed = 0, updates = 0, kept = 0, invalid_states = 0, gaps = 0, repeated = 0;
  double last_update_ms = 0, max_update_ms = 0, last_residual = 0;
};

class LearnerNode {
 public:
  LearnerNode(const LearnerConfig& config, const scenario::Scenario& scenario,
              transport::Participant& participant, const service::Clock& clock,
              spdlog::logger& log);
  void run(const service::StopFlag& stop);
  const LearnerCounters& counters() const { return counters_; }

 private:
  void observe(const messages::WorldState& world);
  void report();

  const scenario::Scenario& scenario_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  simulation::ShadowBeliefLearner learner_;
  transport::Subscriber<messages::WorldState> states_;
  transport::Publisher<messages::ParameterEstimates> estimates_;
  transport::Publisher<messages::Telemetry> telemetry_;
  service::TelemetryFigures figures_;
  messages::ParameterEstimates estimate_;
  LearnerCounters counters_;
  std::optional<std::uint64_t> last_cycle_;
};

}  // namespace gpgstack::learner
