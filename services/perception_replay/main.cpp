// gpgstack-perception-replay: publishes the world state every cycle, from a
// closed-loop traffic simulation of a scenario or from a record file.
//
//   gpgstack-perception-replay --config config/services/perception_replay.yaml
//       --human stubborn --clock lockstep --record run/world.gpgrec --result run/result.yaml
//
// Exits 0 when the run is complete (or stopped by SIGINT/SIGTERM), 2 for a bad
// option or config, 3 when another perception source is on the domain, 4 when no
// planner answered the first world state, 1 for other failures.
#include "perception_config.hpp"
#include "perception_node.hpp"

#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/service_options.hpp"

#include <CLI/CLI.hpp>

using namespace gpgstack;

int main(int argc, char** argv) {
  CLI::App app{
      "gpgstack-perception-replay: the world state of a simulated or recorded run, over DDS"};
  service::ServiceCommandLine common;
  service::add_service_options(app, common);
  std::optional<std::string> scenario_file, human, clock, limits, record_in, belief;
  std::optional<int> episodes;
  std::optional<double> duration_s;
  std::optional<int> steps, lockstep_timeout_ms, startup_timeout_ms, simulation_nice,
      simulation_cpu;
  std::optional<double> rate;
  std::optional<bool> learning;
  std::string record_out, result_out;
  app.add_option("--scenario", scenario_file, "scenario file (overrides the config's)");
  app.add_option("--human", human, "the human drivers' true behaviour");
  app.add_option("--clock", clock, "lockstep or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--limits", limits, "the human solvers' limits: deterministic or realtime")
      ->check(CLI::IsMember({"deterministic", "realtime"}));
  app.add_option("--episodes", episodes,
                 "soak: run the scenario this many times, the human behaviour alternating "
                 "(0: until --duration-s)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--duration-s", duration_s,
                 "soak: stop after the episode running when this many seconds have passed")
      ->check(CLI::Range(0.0, 30.0 * 24 * 3600));
  app.add_option("--steps", steps, "steps to run (default: the scenario's)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--simulation-nice", simulation_nice,
                 "nice value of the human drivers' simulation thread (0-19)")
      ->check(CLI::Range(0, 19));
  app.add_option("--simulation-cpu", simulation_cpu, "CPU of that thread (-1: any)")
      ->check(CLI::Range(-1, 1023));
  app.add_option("--lockstep-timeout-ms", lockstep_timeout_ms)->check(CLI::Range(10, 600000));
  app.add_option("--startup-timeout-ms", startup_timeout_ms)->check(CLI::Range(10, 600000));
  app.add_option("--replay", record_in, "replay the world states of this record file open loop");
  app.add_option("--rate", rate, "replay speed factor (1: real time)")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_option("--belief", belief, "for the result file: the planners' initial belief");
  app.add_option("--learning", learning, "for the result file: whether the planners learn");
  app.add_option("--record", record_out, "write the published world states to this record file");
  app.add_option("--result", result_out, "write the run's result (potential, violation) as YAML");
  CLI11_PARSE(app, argc, argv);
  auto log = service::make_logger("perception_replay", common.log_level);
  service::StopFlag& stop = service::StopFlag::install();
  perception::PerceptionConfig config;
  scenario::Scenario scene;
  try {
    if (!common.config_file.empty())
      config = perception::load_perception_config(common.config_file);
    if (scenario_file) config.scenario = *scenario_file;
    if (human) config.human = *human;
    if (clock) config.clock = *perception::kCycleClockNames.parse(*clock);
    if (limits) config.limits = *solver::parse_limit_mode(*limits);
    if (steps) config.steps = *steps;
    if (episodes) config.episodes = *episodes;
    if (duration_s) config.duration_s = *duration_s;
    if (config.episodes == 0 && config.duration_s <= 0.0)
      throw std::invalid_argument("--episodes 0 (until --duration-s) needs a --duration-s");
    if (simulation_nice) config.simulation_nice = *simulation_nice;
    if (simulation_cpu) config.simulation_cpu = *simulation_cpu;
    if (lockstep_timeout_ms)
      config.lockstep_timeout = std::chrono::milliseconds(*lockstep_timeout_ms);
    if (startup_timeout_ms) config.startup_timeout = std::chrono::milliseconds(*startup_timeout_ms);
    if (record_in) {
      config.source = perception::Source::Record;
      config.record_in = *record_in;
    }
    if (rate) config.rate = *rate;
    if (belief) config.belief = *belief;
    if (learning) config.learning = *learning;
    const std::string path =
        scenario_file ? config.scenario : service::relative_to(common.config_file, config.scenario);
    scene = scenario::load_scenario(path);
    (void)scene.with_human_behaviour(config.human);  // an unknown behaviour fails here, clearly
    log->info("config {}; scenario {}",
              common.config_file.empty() ? "(defaults)" : common.config_file, path);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 2;
  }
  return service::run_with_participant(
      common, "perception_replay", *log, [&](transport::Participant& p) {
        perception::PerceptionNode node(config, scene, p, service::SystemClock::instance(), *log,
                                        record_out, result_out);
        return node.run(stop);
      });
}
