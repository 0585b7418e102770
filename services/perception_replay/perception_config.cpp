#include "perception_config.hpp"

namespace gpgstack::perception {

const config::ParameterTable<PerceptionConfig>& perception_parameters() {
  using C = PerceptionConfig;
  static const config::ParameterTable<C> table =
      config::ParameterTable<C>()
          .choice("source", &C::source, kSourceNames,
                  "simulation (the closed loop) or record (an open-loop replay of record_in)")
          .text("scenario", &C::scenario, "the scenario file, relative to the config file")
          .text("human", &C::human, "the human drivers' true behaviour")
          .choice("clock", &C::clock, kCycleClockNames,
                  "lockstep: the next cycle starts when every planner has answered this one (or "
                  "lockstep_timeout_ms passed), reproducible; realtime: a fixed Ts tick")
          .choice("limits", &C::limits, solver::kLimitModeNames,
                  "the human drivers' solvers: deterministic drops their wall-clock caps")
          .integer("steps", &C::steps, 0, 1000000, "steps to run; 0: the scenario's")
          .integer("episodes", &C::episodes, 0, 1000000,
                   "soak runs: the scenario runs this many episodes, each from its initial "
                   "state, the human behaviour alternating through every one the scenario "
                   "defines, starting with `human`; cycle numbers go on across them, one left out "
                   "between two (0: until duration_s)")
          .number("duration_s", &C::duration_s, 0.0, 30.0 * 24 * 3600,
                  "with episodes: stop after the episode running when this much time has passed "
                  "(0: no limit; with episodes 0 it must be set)")
          .integer("simulation_nice", &C::simulation_nice, 0, 19,
                   "nice value of the thread that simulates the human drivers: it is the world, "
                   "not the car, and a higher value leaves the CPU to the planners first (0: the "
                   "service's own priority)")
          .integer("simulation_cpu", &C::simulation_cpu, -1, 1023,
                   "CPU of that thread (-1: any); deploy/launch.sh puts it apart from the "
                   "latency-critical chain")
          .milliseconds("lockstep_timeout_ms", &C::lockstep_timeout, 10, 600000,
                        "lockstep: how long to wait for every planner's answer to a world state "
                        "before going on without it (the cars follow their last plans)")
          .milliseconds("repeat_ms", &C::repeat, 5, 10000,
                        "lockstep: the world state is sent again this often until every planner "
                        "has answered it (the state topic is best effort)")
          .milliseconds("startup_timeout_ms", &C::startup_timeout, 10, 600000,
                        "before the first cycle, wait this long for every planner to be there")
          .text("record_in", &C::record_in, "record source: the record file to replay")
          .number("rate", &C::rate, 0.01, 1000.0,
                  "record source: the replay speed (1: real time, 2: twice as fast)")
          .text("belief", &C::belief,
                "for the result file: the planners' initial belief (perception does not use it)")
          .boolean("learning", &C::learning,
                   "for the result file: whether the planners learn (perception does not use "
                   "it)");
  return table;
}

std::string check(const PerceptionConfig& c) {
  if (c.source == Source::Record && c.record_in.empty()) return "source: record needs record_in";
  if (c.episodes == 0 && c.duration_s <= 0.0)
    return "episodes: 0 (until duration_s) needs a duration_s";
  return {};
}

PerceptionConfig load_perception_config(const std::string& path) {
  return config::load_config(path, perception_parameters(), &check);
}

}  // namespace gpgstack::perception
