// gpgstack-soak-report: the report of a soak run (deploy/soak.sh writes its inputs).
//
//   gpgstack-soak-report --record RUN/record.gpgrec --processes RUN/processes.csv --out RUN/soak
//
// With --check, the thresholds of a passing soak (#13; options below) are checked.
// Exit 0 with the report written (and the check passed); 1 when a threshold is
// exceeded, each named; 2 for an unreadable or cut input (named).
#include "soak_report.hpp"

#include "gpgstack/scenario/scenario.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

using namespace gpgstack;

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-soak-report: latency, deadlines, CPU and memory of a soak run"};
  std::string record, processes, out, title = "soak", scenario_file;
  double warmup_s = 60.0;
  bool check = false;
  telemetry::SoakThresholds limits;
  app.add_option("--record", record, "telemetry's record of the run")->required();
  app.add_option("--processes", processes, "deploy/soak.sh's /proc samples (CSV)")->required();
  app.add_option("--out", out, "folder for the report and its plots")->required();
  app.add_option("--warmup-s", warmup_s, "memory growth is measured after this")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--title", title);
  app.add_option("--scenario", scenario_file, "the scenario, to name the vehicles");
  app.add_flag("--check", check, "exit 1 when a threshold below is exceeded (each named)");
  app.add_option("--max-deadline-misses", limits.max_deadline_misses)
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-e2e-over-solve-ms", limits.max_e2e_p99_over_solve_p99_ms,
                 "each planner's end-to-end p99 at most its solve p99 plus this")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-growth-mb", limits.max_growth_mb,
                 "resident memory growth of any process after the warm-up")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-reliable-lost", limits.max_reliable_lost)
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    std::map<int, std::string> names;
    if (!scenario_file.empty()) {
      const scenario::Scenario s = scenario::load_scenario(scenario_file);
      for (std::size_t i = 0; i < s.game.vehicles.size(); ++i)
        names[static_cast<int>(i)] = s.game.vehicles[i].name;
    }
    telemetry::TelemetryCore core({.deadline = std::chrono::milliseconds(200),
                                   .max_samples = 500000,
                                   .vehicle_names = names});
    records::RecordReader in(record);
    while (std::optional<records::RecordEntry> e = in.next()) core.observe(*e);
    if (in.error()) throw std::runtime_error(in.error()->message);
    const auto samples = telemetry::read_process_samples(processes);
    const telemetry::SoakFigures f =
        telemetry::write_soak_report(core, samples, {.warmup_s = warmup_s, .title = title}, out);
    std::printf(
        "soak: %.0f s, %llu world states, %llu plans (%llu solved, %llu shifted, %llu safe stops, "
        "%llu late), %.0f deadline misses; e2e p99 %.2f ms (solve p99 %.2f ms); memory growth "
        "at most %.3f MB/h (%.3f MB); report in %s\n",
        f.duration_s, static_cast<unsigned long long>(f.world_states),
        static_cast<unsigned long long>(f.plans), static_cast<unsigned long long>(f.solved),
        static_cast<unsigned long long>(f.shifted), static_cast<unsigned long long>(f.safe_stops),
        static_cast<unsigned long long>(f.late), f.deadline_misses, f.e2e_p99_ms, f.solve_p99_ms,
        f.max_growth_mb_per_hour, f.max_growth_mb, out.c_str());
    std::printf(
        "soak: reliable topics: %.0f not delivered, %.0f reported lost by readers; %.0f "
        "superseded in a busy reader's queue\n",
        f.reliable_delivery_lost, f.reliable_samples_lost, f.superseded);
    if (!check) return 0;
    const std::vector<std::string> failed = telemetry::check_soak(f, limits);
    for (const std::string& why : failed)
      std::fprintf(stderr, "soak check failed: %s\n", why.c_str());
    if (failed.empty()) std::printf("soak check passed\n");
    return failed.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpgstack-soak-report: %s\n", e.what());
    return 2;
  }
}
