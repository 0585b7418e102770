// gpgstack-learner: the online learner of one autonomous car's beliefs of the
// human drivers, as a DDS service.
//
//   gpgstack-learner --config config/services/learner.yaml --vehicle red --belief stubborn
//
// Exits 0 on SIGINT/SIGTERM, 2 for a bad option or config, 1 when DDS fails.
#include "learner_node.hpp"

#include "gpgstack/service/service_options.hpp"

#include <CLI/CLI.hpp>

using namespace gpgstack;

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-learner: learns the human drivers' cost parameters, over DDS"};
  service::ServiceCommandLine common;
  service::add_service_options(app, common);
  std::optional<std::string> scenario_file, vehicle, belief, limits;
  app.add_option("--scenario", scenario_file, "scenario file (overrides the config's)");
  app.add_option("--vehicle", vehicle, "the autonomous vehicle whose beliefs are learned");
  app.add_option("--belief", belief, "its initial belief of the humans");
  app.add_option("--limits", limits, "deterministic or realtime")
      ->check(CLI::IsMember({"deterministic", "realtime"}));
  CLI11_PARSE(app, argc, argv);
  auto log = service::make_logger("learner", common.log_level);
  service::StopFlag& stop = service::StopFlag::install();
  learner::LearnerConfig config;
  scenario::Scenario scene;
  try {
    if (!common.config_file.empty()) config = learner::load_learner_config(common.config_file);
    if (scenario_file) config.scenario = *scenario_file;
    if (vehicle) config.vehicle = *vehicle;
    if (belief) config.belief = *belief;
    if (limits) config.limits = *solver::parse_limit_mode(*limits);
    const std::string path =
        scenario_file ? config.scenario : service::relative_to(common.config_file, config.scenario);
    scene = scenario::load_scenario(path);
    log->info("config {}; scenario {}",
              common.config_file.empty() ? "(defaults)" : common.config_file, path);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 2;
  }
  return service::run_with_participant(common, "learner", *log, [&](transport::Participant& p) {
    learner::LearnerNode node(config, scene, p, service::SystemClock::instance(), *log);
    node.run(stop);
    return 0;
  });
}
