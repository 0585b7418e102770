// gpgstack-learner: the online learner of one autonomous car's beliefs of the
// human drivers, as a DDS service.
//
//   gpgstack-learner --config config/services/learner.yaml --vehicle red --belief stubborn
//
// Exits 0 on SIGINT/SIGTERM, 2 for a bad option or config, 1 when DDS fails.
#include "learner_node.hpp"

#include "gpgstack/service/parameter_bounds_file.hpp"
#include "gpgstack/service/service_options.hpp"

#include <CLI/CLI.hpp>

using namespace gpgstack;

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-learner: learns the human drivers' cost parameters, over DDS"};
  service::ServiceCommandLine common;
  service::add_service_options(app, common);
  std::optional<std::string> scenario_file, vehicle, belief, limits, unshared_belief, bounds_file;
  std::optional<bool> sharing_on, wait_for_shared;
  std::optional<int> max_stamp_skew_ms;
  app.add_option("--scenario", scenario_file, "scenario file (overrides the config's)");
  app.add_option("--vehicle", vehicle, "the autonomous vehicle whose beliefs are learned");
  app.add_option("--belief", belief, "its initial belief of the humans");
  app.add_option("--limits", limits, "deterministic or realtime")
      ->check(CLI::IsMember({"deterministic", "realtime"}));
  app.add_option("--sharing", sharing_on,
                 "true or false: follow the other cars' shared parameters");
  app.add_option("--unshared-belief", unshared_belief,
                 "the other cars' behaviour believed while they share nothing");
  app.add_option("--parameter-bounds", bounds_file, "bounds of received shared parameters")
      ->check(CLI::ExistingFile);
  app.add_option("--wait-for-shared", wait_for_shared,
                 "true or false: wait for the other cars' parameters before the first state");
  app.add_option("--max-stamp-skew-ms", max_stamp_skew_ms,
                 "refuse world states stamped further than this from now")
      ->check(CLI::Range(1, 3600000));
  CLI11_PARSE(app, argc, argv);
  auto log = service::make_logger("learner", common.log_level);
  service::StopFlag& stop = service::StopFlag::install();
  learner::LearnerConfig config;
  scenario::Scenario scene;
  sharing::ParameterBounds bounds;
  std::string identity;
  try {
    if (!common.config_file.empty()) config = learner::load_learner_config(common.config_file);
    if (scenario_file) config.scenario = *scenario_file;
    if (vehicle) config.vehicle = *vehicle;
    if (belief) config.belief = *belief;
    if (limits) config.limits = *solver::parse_limit_mode(*limits);
    if (sharing_on) config.sharing = *sharing_on;
    if (unshared_belief) config.unshared_belief = *unshared_belief;
    if (wait_for_shared) config.wait_for_shared = *wait_for_shared;
    if (max_stamp_skew_ms) config.max_stamp_skew = std::chrono::milliseconds(*max_stamp_skew_ms);
    const std::string path =
        scenario_file ? config.scenario : service::relative_to(common.config_file, config.scenario);
    scene = scenario::load_scenario(path);
    if (config.sharing)
      bounds =
          service::parameter_bounds_for(bounds_file, common.config_file, config.parameter_bounds);
    if (scene.is_autonomous_player(scene.game.vehicle_index(config.vehicle)))
      identity = config.vehicle;
    log->info("config {}; scenario {}",
              common.config_file.empty() ? "(defaults)" : common.config_file, path);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 2;
  }
  return service::run_with_participant(
      common, "learner", *log,
      [&](transport::Participant& p) {
        learner::LearnerNode node(config, scene, p, service::SystemClock::instance(), *log, bounds);
        node.run(stop);
        return 0;
      },
      identity);
}
