#pragma once
// The perception-replay service: publishes the world state every cycle, either
// from a closed-loop traffic simulation of a scenario (humans and obstacles
// simulated, each autonomous car driven by the plans its planner publishes) or
// from a record file replayed open loop. Counts and logs a second perception
// source on its domain and goes on; takes each car's plans from that car's topic
// alone. Owns its endpoints; all work is on its own thread.
#include "perception_config.hpp"
#include "plan_follower.hpp"

#include "gpgstack/records/record_file.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/clock.hpp"
#include "gpgstack/service/low_priority_worker.hpp"
#include "gpgstack/service/stop_flag.hpp"
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/simulation/traffic_simulation.hpp"
#include "gpgstack/transport/participant.hpp"

#include <spdlog/logger.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gpgstack::perception {

struct PerceptionCounters {
  std::uint64_t cycles = 0, lockstep_timeouts = 0, foreign_states = 0;
  /// Plans on a car's topic that name another vehicle: only that car's planner
  /// writes it (under DDS Security, only that car's identity may).
  std::uint64_t plans_wrong_sender = 0;
  std::uint64_t episodes = 1;
  double last_human_solve_ms = 0, max_human_solve_ms = 0;
};

/// Exit codes of run().
inline constexpr int kRunCompleted = 0, kRunStopped = 0, kStartupTimeout = 4;

class PerceptionNode {
 public:
  /// `record_out`: world states written as a record file (empty: none);
  /// `result_out`: the run's result as YAML (simulation source; empty: none).
  PerceptionNode(const PerceptionConfig& config, const scenario::Scenario& scenario,
                 transport::Participant& participant, const service::Clock& clock,
                 spdlog::logger& log, const std::string& record_out, std::string result_out);
  ~PerceptionNode();
  PerceptionNode(const PerceptionNode&) = delete;
  PerceptionNode& operator=(const PerceptionNode&) = delete;

  int run(const service::StopFlag& stop);
  const PerceptionCounters& counters() const { return counters_; }
  /// Every figure it reported to telemetry, as of its last report.
  const service::TelemetryFigures& figures() const { return figures_; }

 private:
  /// Steps of a simulation run: the config's, at most the scenario's.
  int steps() const;
  int run_simulation(const service::StopFlag& stop);
  /// One episode of the simulation source, its cycles numbered from `offset`.
  int run_episode(const service::StopFlag& stop, std::uint64_t offset);
  /// The human behaviours the episodes go through: `human` first, then every other
  /// one the scenario's humans define, in file order.
  std::vector<std::string> episode_humans() const;
  int run_record(const service::StopFlag& stop);
  void publish(const messages::WorldState& world);
  /// Drains the plan and world-state readers; false when another source was seen.
  void drain();
  bool all_answered(std::uint64_t cycle) const;
  void report(std::int64_t stamp);
  FollowerCounters follower_totals() const;
  void write_result() const;

  PerceptionConfig config_;
  const scenario::Scenario& scenario_;
  const service::Clock& clock_;
  spdlog::logger& log_;
  std::string result_out_;
  std::unique_ptr<simulation::TrafficSimulation> sim_;
  // x_t of every vehicle at each step of the episode, for the cars' progress
  // (simulation::measure_progress) in the result file.
  std::vector<std::vector<Eigen::Vector4d>> history_;
  std::unique_ptr<service::LowPriorityWorker> humans_;  // simulation source: runs their solves
  std::function<void()> plan_humans_;  // records the state just published, plans the humans
  const messages::WorldState* recording_ = nullptr;
  std::vector<PlanFollower> followers_;
  transport::Publisher<messages::WorldState> states_;
  // This process's own world states, and nobody else's: a second source's are
  // counted (foreign_world_states) and logged, and the run goes on; the planners
  // and learners accept one source (transport::WriterTrust).
  transport::Subscriber<messages::WorldState> echo_;
  // One plan reader per autonomous car of the scenario, on that car's topic
  // (transport/car_topics.hpp).
  struct CarPlanReader {
    int vehicle;
    transport::Subscriber<messages::Plan> reader;
    PlanFollower* follower = nullptr;  // the car's controller (simulation source)
  };
  std::vector<CarPlanReader> plans_;
  transport::Publisher<messages::Telemetry> telemetry_;
  service::TelemetryFigures figures_;
  std::unique_ptr<records::RecordWriter> record_;
  PerceptionCounters counters_;
  std::uint64_t current_cycle_ = 0;             // of the world state published last
  std::chrono::steady_clock::time_point t0_{};  // when the realtime ticks started
};

}  // namespace gpgstack::perception
