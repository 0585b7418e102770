#pragma once
// The perception-replay service's parameters (config/services/perception_replay.yaml),
// each declared once in perception_parameters(): key, command-line option, range
// and meaning.
#include "gpgstack/config/parameter_table.hpp"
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
  std::string scenario = "../scenarios/merging.yaml";
  std::string human = "courteous";
  CycleClock clock = CycleClock::Lockstep;
  solver::LimitMode limits = solver::LimitMode::Deterministic;
  int steps = 0;
  int episodes = 1;
  double duration_s = 0.0;
  int simulation_nice = 10;
  int simulation_cpu = -1;
  std::chrono::milliseconds lockstep_timeout{10000};
  std::chrono::milliseconds repeat{50};
  std::chrono::milliseconds startup_timeout{30000};
  std::string record_in;
  double rate = 1.0;
  std::string belief = "courteous";
  bool learning = false;
};

/// Every parameter of the perception-replay config file, declared once.
const config::ParameterTable<PerceptionConfig>& perception_parameters();

/// Empty when the values fit together, else what does not.
std::string check(const PerceptionConfig& config);

/// Reads a perception config; throws config::ConfigError "file:line: key: reason".
PerceptionConfig load_perception_config(const std::string& path);

}  // namespace gpgstack::perception
