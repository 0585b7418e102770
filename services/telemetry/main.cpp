// gpgstack-telemetry: latency, deadline outcomes and every service's figures, as
// a live summary, Prometheus metrics, a record file and an end-of-run report.
//
//   gpgstack-telemetry --config config/services/telemetry.yaml --record run.gpgrec --report-dir run/
//
// Every key of the config file can be overridden on the command line (--http-port
// 0 for http_port: 0). Exits 0 on SIGINT/SIGTERM once the record is flushed and
// the report written, 2 for a bad option or config, 1 when DDS, the record or the
// report fails.
#include "telemetry_config.hpp"
#include "telemetry_node.hpp"

#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/service_options.hpp"

#include <CLI/CLI.hpp>

using namespace gpgstack;

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-telemetry: latency, deadlines, metrics, records and reports, over DDS"};
  service::ServiceCommandLine common;
  service::add_service_options(app, common);
  std::optional<std::string> scenario_file, http_bind, record, report_dir;
  std::optional<int> http_port, deadline_ms, summary_period_ms, processing_nice, arrival_priority;
  std::optional<std::size_t> max_samples, metrics_window;
  app.add_option("--scenario", scenario_file, "scenario file naming the vehicles ('' for none)");
  app.add_option("--http-bind", http_bind, "address of the /metrics endpoint (default loopback)");
  app.add_option("--http-port", http_port, "its port; 0 picks one, -1 serves none")
      ->check(CLI::Range(-1, 65535));
  app.add_option("--deadline-ms", deadline_ms, "plans received later than this are late")
      ->check(CLI::Range(1, 60000));
  app.add_option("--summary-period-ms", summary_period_ms)->check(CLI::Range(100, 3600000));
  app.add_option("--max-samples", max_samples, "latency samples kept per series")
      ->check(CLI::Range(100, 100000000));
  app.add_option("--metrics-window-samples", metrics_window,
                 "samples behind the live quantiles (/metrics, summary line)")
      ->check(CLI::Range(10, 100000000));
  app.add_option("--processing-nice", processing_nice,
                 "nice value of the recording and measuring thread (0-19)")
      ->check(CLI::Range(0, 19));
  app.add_option("--arrival-priority", arrival_priority,
                 "SCHED_FIFO priority of the DDS threads that stamp arrivals (0: normal)")
      ->check(CLI::Range(0, 99));
  app.add_option("--record", record, "record file of every message received");
  app.add_option("--report-dir", report_dir, "folder of the end-of-run report");
  CLI11_PARSE(app, argc, argv);
  auto log = service::make_logger("telemetry", common.log_level);
  service::StopFlag& stop = service::StopFlag::install();
  telemetry::TelemetryConfig config;
  std::string scenario_name;
  std::map<int, std::string> vehicle_names;
  std::vector<std::string> autonomous_cars;
  try {
    if (!common.config_file.empty()) config = telemetry::load_telemetry_config(common.config_file);
    if (scenario_file) config.scenario = *scenario_file;
    if (http_bind) config.http_bind = *http_bind;
    if (http_port) config.http_port = *http_port;
    if (deadline_ms) config.deadline = std::chrono::milliseconds(*deadline_ms);
    if (summary_period_ms) config.summary_period = std::chrono::milliseconds(*summary_period_ms);
    if (max_samples) config.max_samples = *max_samples;
    if (processing_nice) config.processing_nice = *processing_nice;
    if (arrival_priority) config.arrival_priority = *arrival_priority;
    if (metrics_window) config.metrics_window = *metrics_window;
    if (record) config.record = *record;
    if (report_dir) config.report_dir = *report_dir;
    if (const std::string e = telemetry::check(config); !e.empty()) throw std::invalid_argument(e);
    std::string path = "(none)";
    if (!config.scenario.empty()) {
      path = scenario_file ? config.scenario
                           : service::relative_to(common.config_file, config.scenario);
      const scenario::Scenario scene = scenario::load_scenario(path);
      scenario_name = scene.name;
      for (std::size_t i = 0; i < scene.game.vehicles.size(); ++i)
        vehicle_names[static_cast<int>(i)] = scene.game.vehicles[i].name;
      for (int v : scene.game.players)
        if (scene.is_autonomous_player(v))
          autonomous_cars.push_back(scene.game.vehicles[static_cast<std::size_t>(v)].name);
    }
    log->info("config {}; scenario {}",
              common.config_file.empty() ? "(defaults)" : common.config_file, path);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 2;
  }
  // The DDS threads stamp the arrivals: at arrival_priority (the node's thread
  // returns to normal scheduling).
  return service::run_with_participant(
      common, "telemetry", *log,
      [&](transport::Participant& p) {
        telemetry::TelemetryNode node(config, scenario_name, vehicle_names, p,
                                      service::SystemClock::instance(), *log, autonomous_cars);
        return node.run(stop);
      },
      {}, config.arrival_priority);
}
