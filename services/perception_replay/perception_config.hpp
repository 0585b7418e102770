#pragma once
// The perception-replay service's parameters (config/services/perception_replay.yaml),
// each a key of the file and a command-line override of the same name.
#include "gpgstack/solver/alm_solver.hpp"

#include <chrono>
#include <string>

namespace gpgstack::perception {

enum class CycleClock {
  /// The next cycle starts when every planner has answered this one (or the
  /// lockstep timeout passed): reproducible runs.
  Lockstep,
  /// A fixed Ts tick, whatever happens.
  Realtime,
};
inline constexpr names::NameTable kCycleClockNames{
    std::pair{CycleClock::Lockstep, std::string_view("lockstep")},
    std::pair{CycleClock::Realtime, std::string_view("realtime")}};

enum class Source { Simulation, Record };
inline constexpr names::NameTable kSourceNames{
    std::pair{Source::Simulation, std::string_view("simulation")},
    std::pair{Source::Record, std::string_view("record")}};

struct PerceptionConfig {
  Source source = Source::Simulation;
  std::string scenario = "../scenarios/merging.yaml";  ///< relative to the config file
  std::string human = "courteous";                     ///< the human drivers' true behaviour
  CycleClock clock = CycleClock::Lockstep;
  /// The human drivers' solvers: deterministic drops their wall-clock caps.
  solver::LimitMode limits = solver::LimitMode::Deterministic;
  int steps = 0;  ///< 0: the scenario's
  /// Soak runs: the scenario runs this many episodes, each from its initial state
  /// (0: until duration_s), the human behaviour alternating through every one the
  /// scenario defines, starting with `human`. Cycle numbers go on across episodes,
  /// with one left out between two, so that no learner takes the jump for a step.
  int episodes = 1;
  /// With episodes: stop after the episode running when this much time has passed
  /// (0: no limit; with episodes 0 it must be set).
  double duration_s = 0.0;
  /// Nice value of the thread that simulates the human drivers (0 … 19). Their
  /// solves start with the planners' on every world state; on a small machine a
  /// higher value leaves the CPU to the planners first (it is the world being
  /// simulated, not a part of the car). 0: the service's own priority.
  int simulation_nice = 10;
  /// CPU of that thread (−1: any). deploy/launch.sh puts it on another CPU than the
  /// latency-critical chain (perception's publishing thread, the planner, telemetry).
  int simulation_cpu = -1;
  /// Lockstep: how long to wait for every planner's answer to a world state before
  /// going on without it (the cars then follow their last plans).
  std::chrono::milliseconds lockstep_timeout{10000};
  /// Lockstep: the world state is sent again this often until every planner has
  /// answered it (the state topic is best effort).
  std::chrono::milliseconds repeat{50};
  /// Lockstep: before the first cycle, wait this long for every planner to be there.
  std::chrono::milliseconds startup_timeout{30000};
  /// Record source: the file, and the replay speed (1 = real time, 2 = twice as fast).
  std::string record_in;
  double rate = 1.0;
  /// What the run is, for its result file: the planners' initial belief and whether
  /// they learn (perception itself does not use them).
  std::string belief = "courteous";
  bool learning = false;
};

/// Reads a perception config; throws config::ConfigError "file:line: key: reason".
PerceptionConfig load_perception_config(const std::string& path);

}  // namespace gpgstack::perception
