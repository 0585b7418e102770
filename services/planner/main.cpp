// gpgstack-planner: the GPG planner of one autonomous car, as a DDS service.
//
//   gpgstack-planner --config config/services/planner.yaml --vehicle red --dds cyclonedds
//
// Every key of the config file can be overridden on the command line (--deadline-ms
// 150 for deadline_ms: 150). Exits 0 on SIGINT/SIGTERM after the cycle in
// progress, 2 for a bad option or config, 1 when DDS fails.
#include "planner_config.hpp"
#include "planner_node.hpp"

#include "gpgstack/config/config_error.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/parameter_bounds_file.hpp"
#include "gpgstack/service/service_options.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>

using namespace gpgstack;

namespace {

struct Overrides {
  std::optional<std::string> scenario, vehicle, belief, limits;
  std::optional<int> deadline_ms, publish_margin_ms, estimate_timeout_ms, state_timeout_ms,
      telemetry_every, every, realtime_priority, cpu, max_stamp_skew_ms, max_estimate_age_ms;
  std::optional<std::string> inject_solve_delay;
  std::optional<bool> wait_for_estimates;
  std::optional<bool> sharing, wait_for_shared;
  std::optional<int> sharing_validity_ms, sharing_period_ms, shared_timeout_ms;
  std::optional<std::string> unshared_belief, parameter_bounds, change_own_parameter;
  bool lock_memory = false;
};

void add_overrides(CLI::App& app, Overrides& o) {
  app.add_option("--scenario", o.scenario, "scenario file (overrides the config's)");
  app.add_option("--vehicle", o.vehicle, "the autonomous vehicle to plan for: name or id");
  app.add_option("--belief", o.belief, "the human behaviour believed until the first estimate");
  app.add_option("--limits", o.limits, "deterministic or realtime")
      ->check(CLI::IsMember({"deterministic", "realtime"}));
  app.add_option("--deadline-ms", o.deadline_ms)->check(CLI::Range(10, 10000));
  app.add_option("--publish-margin-ms", o.publish_margin_ms)->check(CLI::Range(0, 1000));
  app.add_option("--wait-for-estimates", o.wait_for_estimates, "true or false");
  app.add_option("--estimate-timeout-ms", o.estimate_timeout_ms)->check(CLI::Range(1, 600000));
  app.add_option("--state-timeout-ms", o.state_timeout_ms)->check(CLI::Range(10, 600000));
  app.add_option("--max-stamp-skew-ms", o.max_stamp_skew_ms)->check(CLI::Range(1, 3600000));
  app.add_option("--max-estimate-age-ms", o.max_estimate_age_ms)->check(CLI::Range(1, 3600000));
  app.add_option("--telemetry-every", o.telemetry_every)->check(CLI::Range(1, 10000));
  app.add_option("--inject-solve-delay", o.inject_solve_delay,
                 "test option: make a solve late by this much, e.g. 300ms");
  app.add_option("--every", o.every, "with --inject-solve-delay: every this many cycles")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--sharing", o.sharing,
                 "true or false: share this car's parameters and use the other cars'");
  app.add_option("--sharing-validity-ms", o.sharing_validity_ms)->check(CLI::Range(10, 3600000));
  app.add_option("--sharing-period-ms", o.sharing_period_ms)->check(CLI::Range(10, 3600000));
  app.add_option("--parameter-bounds", o.parameter_bounds,
                 "bounds of received shared parameters (config/sharing/parameter_bounds.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--unshared-belief", o.unshared_belief,
                 "the other cars' behaviour believed while they share nothing");
  app.add_option("--wait-for-shared", o.wait_for_shared,
                 "true or false: wait for the other cars' parameters before cycle 0");
  app.add_option("--shared-timeout-ms", o.shared_timeout_ms)->check(CLI::Range(1, 600000));
  app.add_option("--change-own-parameter", o.change_own_parameter,
                 "test option CYCLE:NAME=VALUE: this car's parameter NAME becomes VALUE at CYCLE");
  app.add_flag("--lock-memory", o.lock_memory, "mlockall; reported when not permitted");
  app.add_option("--realtime-priority", o.realtime_priority, "SCHED_FIFO priority (1-99)")
      ->check(CLI::Range(1, 99));
  app.add_option("--cpu", o.cpu, "pin to this CPU")->check(CLI::Range(0, 1023));
}

std::chrono::milliseconds parse_duration(const std::string& text) {
  std::size_t used = 0;
  const double value = std::stod(text, &used);
  const std::string unit = text.substr(used);
  double ms = value;
  if (unit == "s")
    ms = value * 1e3;
  else if (unit != "ms" && !unit.empty())
    throw std::invalid_argument("--inject-solve-delay " + text + ": the unit must be ms or s");
  if (!(ms >= 0 && ms <= 60000))
    throw std::invalid_argument("--inject-solve-delay " + text + ": must be in [0, 60 s]");
  return std::chrono::milliseconds(static_cast<long>(ms));
}

// CYCLE:NAME=VALUE, e.g. 20:headway=5.0.
void parse_change(const std::string& text, planner::PlannerConfig& c) {
  const std::size_t colon = text.find(':'), equals = text.find('=');
  auto bad = [&] {
    return std::invalid_argument("--change-own-parameter " + text +
                                 ": expected CYCLE:NAME=VALUE, e.g. 20:headway=5.0");
  };
  if (colon == std::string::npos || equals == std::string::npos || equals < colon) throw bad();
  const std::string cycle = text.substr(0, colon), value = text.substr(equals + 1);
  std::size_t cycle_used = 0, value_used = 0;
  try {
    c.change_cycle = std::stoll(cycle, &cycle_used);
    c.change_value = std::stod(value, &value_used);
  } catch (const std::logic_error&) {  // no number, or out of range
    throw bad();
  }
  c.change_parameter = text.substr(colon + 1, equals - colon - 1);
  if (cycle_used != cycle.size() || c.change_cycle < 0 || value_used != value.size() ||
      !std::isfinite(c.change_value) || c.change_parameter.empty())
    throw bad();
}

void apply(const Overrides& o, planner::PlannerConfig& c) {
  if (o.scenario) c.scenario = *o.scenario;
  if (o.vehicle) c.vehicle = *o.vehicle;
  if (o.belief) c.belief = *o.belief;
  if (o.limits) c.limits = *solver::parse_limit_mode(*o.limits);
  if (o.deadline_ms) c.deadline = std::chrono::milliseconds(*o.deadline_ms);
  if (o.publish_margin_ms) c.publish_margin = std::chrono::milliseconds(*o.publish_margin_ms);
  if (o.wait_for_estimates) c.wait_for_estimates = *o.wait_for_estimates;
  if (o.estimate_timeout_ms) c.estimate_timeout = std::chrono::milliseconds(*o.estimate_timeout_ms);
  if (o.state_timeout_ms) c.state_timeout = std::chrono::milliseconds(*o.state_timeout_ms);
  if (o.max_stamp_skew_ms) c.max_stamp_skew = std::chrono::milliseconds(*o.max_stamp_skew_ms);
  if (o.max_estimate_age_ms) c.max_estimate_age = std::chrono::milliseconds(*o.max_estimate_age_ms);
  if (o.telemetry_every) c.telemetry_every = *o.telemetry_every;
  if (o.inject_solve_delay) c.inject_solve_delay = parse_duration(*o.inject_solve_delay);
  if (o.every) c.inject_every = *o.every;
  if (c.inject_solve_delay.count() > 0 && c.inject_every == 0) c.inject_every = 1;
  if (o.sharing) c.sharing = *o.sharing;
  if (o.sharing_validity_ms) c.sharing_validity = std::chrono::milliseconds(*o.sharing_validity_ms);
  if (o.sharing_period_ms) c.sharing_period = std::chrono::milliseconds(*o.sharing_period_ms);
  if (o.unshared_belief) c.unshared_belief = *o.unshared_belief;
  if (o.wait_for_shared) c.wait_for_shared = *o.wait_for_shared;
  if (o.shared_timeout_ms) c.shared_timeout = std::chrono::milliseconds(*o.shared_timeout_ms);
  if (o.change_own_parameter) parse_change(*o.change_own_parameter, c);
  if (o.lock_memory) c.lock_memory = true;
  if (o.realtime_priority) c.realtime_priority = *o.realtime_priority;
  if (o.cpu) c.cpu = *o.cpu;
  if (const std::string e = planner::check(c); !e.empty()) throw std::invalid_argument(e);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-planner: the GPG planner of one autonomous car, over DDS"};
  service::ServiceCommandLine common;
  service::add_service_options(app, common);
  Overrides overrides;
  add_overrides(app, overrides);
  bool list_autonomous = false;
  app.add_flag("--list-autonomous", list_autonomous,
               "print the scenario's autonomous cars, one name per line, and exit");
  CLI11_PARSE(app, argc, argv);
  auto log = service::make_logger("planner", common.log_level);
  service::StopFlag& stop = service::StopFlag::install();
  planner::PlannerConfig config;
  scenario::Scenario scene;
  sharing::ParameterBounds bounds;
  std::string identity;  // a secure DDS config's default identity: the vehicle's name
  try {
    if (!common.config_file.empty()) config = planner::load_planner_config(common.config_file);
    apply(overrides, config);
    const std::string scenario_path =
        overrides.scenario ? config.scenario
                           : service::relative_to(common.config_file, config.scenario);
    scene = scenario::load_scenario(scenario_path);
    if (list_autonomous) {
      for (int p : scene.game.players)
        if (scene.is_autonomous_player(p))
          std::printf("%s\n", scene.game.vehicles[static_cast<std::size_t>(p)].name.c_str());
      return 0;
    }
    if (config.sharing)
      bounds = service::parameter_bounds_for(overrides.parameter_bounds, common.config_file,
                                             config.parameter_bounds);
    if (scene.is_autonomous_player(scene.game.vehicle_index(config.vehicle)))
      identity = config.vehicle;
    log->info("config {}; scenario {}",
              common.config_file.empty() ? "(defaults)" : common.config_file, scenario_path);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 2;
  }
  return service::run_with_participant(
      common, "planner", *log,
      [&](transport::Participant& p) {
        planner::PlannerNode node(config, scene, p, service::SystemClock::instance(), *log, bounds);
        node.run(stop);
        return 0;
      },
      identity, config.realtime_priority);
}
