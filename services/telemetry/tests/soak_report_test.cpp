// The soak report from hand-made inputs: the /proc samples' CPU load and memory
// growth per hour after the warm-up, the per-minute latency table, the threshold
// figures, and the plots' content (one polyline per process, its last point at
// the last sample).
#include "soak_report.hpp"
#include "process_samples.hpp"

#include "gpgstack/plots/svg_points.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gpgstack::telemetry {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two hours of samples every 60 s: the planner grows 1 MB per hour after a
// 10-minute warm-up (8 MB in it), uses 0.2 s of CPU per 60 s; the learner is flat.
std::filesystem::path samples_file() {
  const auto path = std::filesystem::path(::testing::TempDir()) / "gpgstack_processes.csv";
  std::ofstream out(path);
  out << "time_s,process,pid,cpu_s,rss_kb\n";
  for (int k = 0; k <= 120; ++k) {
    const double t = 60.0 * k;
    const double planner_mb = t < 600 ? 10.0 + 8.0 * t / 600 : 18.0 + (t - 600) / 3600.0;
    out << t << ",planner,11," << 0.2 * k << "," << planner_mb * 1024 << "\n";
    out << t << ",learner,12," << 0.6 * k << "," << 30 * 1024 << "\n";
  }
  return path;
}

TEST(ProcessSamples, GrowthPerHourIsMeasuredAfterTheWarmup) {
  const auto series = read_process_samples(samples_file().string());
  ASSERT_EQ(series.size(), 2u);
  const ProcessFigures p = process_figures(series.at("planner"), 600.0);
  EXPECT_NEAR(p.growth_mb_per_hour, 1.0, 1e-6);
  EXPECT_NEAR(p.growth_mb, 110.0 / 60.0, 1e-3);  // 110 minutes after the warm-up (CSV rounding)
  EXPECT_NEAR(p.rss_mb_start, 18.0, 1e-9);
  EXPECT_NEAR(p.cpu_percent_mean, 100.0 * 0.2 / 60.0, 1e-9);
  const ProcessFigures l = process_figures(series.at("learner"), 600.0);
  EXPECT_NEAR(l.growth_mb_per_hour, 0.0, 1e-9);
  EXPECT_NEAR(l.cpu_percent_max, 1.0, 1e-9);
}

TEST(ProcessSamples, ABadRowIsNamedWithItsLine) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "gpgstack_bad_processes.csv";
  std::ofstream(path)
      << "time_s,process,pid,cpu_s,rss_kb\n1,planner,3,0.1,2048\n2,planner,3,x,2048\n";
  try {
    read_process_samples(path.string());
    ADD_FAILURE() << "read a bad row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":3: not a number"), std::string::npos) << e.what();
  }
}

TEST(SoakReport, TablesFiguresAndPlotsOfARun) {
  TelemetryCore core({.deadline = std::chrono::milliseconds(200),
                      .max_samples = 1000,
                      .vehicle_names = {{0, "red"}}});
  // 150 cycles over 150 s: each plan 2 ms after its state, cycle 100 (minute 1) 250 ms late.
  for (std::uint64_t c = 0; c < 150; ++c) {
    const std::int64_t stamp = kT0 + static_cast<std::int64_t>(c) * 1000 * kMs;
    messages::WorldState w;
    w.cycle = c;
    w.stamp_ns = stamp;
    w.vehicles = {{.id = 0, .role = messages::VehicleRole::Autonomous}};
    core.observe({stamp, "gpgstack/world_state", w});
    messages::Plan p;
    p.vehicle_id = 0;
    p.cycle = c;
    p.world_stamp_ns = stamp;
    const std::int64_t after = (c == 100 ? 250 : 2) * kMs;
    p.stamp_ns = stamp + after - kMs / 2;
    p.status = messages::PlanStatus::Solved;
    p.solver.solve_time_ms = 1.5;
    core.observe({stamp + after, "gpgstack/plan", p});
  }
  // The planner's telemetry: sequence numbers 1, 2, 4 (3 never arrived); its last
  // figures say it wrote 152 plans, 2 more than the record has.
  for (const std::uint64_t n : {1u, 2u, 4u}) {
    messages::Telemetry t;
    t.service = "planner/red";
    t.sequence_number = n;
    t.figures = {{"plans_published", n == 4 ? 152.0 : 10.0 * static_cast<double>(n)},
                 {"samples_lost/gpgstack/world_state", n == 4 ? 5.0 : 0.0},
                 {"overflowed/gpgstack/parameter_estimates", n == 4 ? 1.0 : 0.0}};
    core.observe({kT0 + 150'000 * kMs, "gpgstack/telemetry", t});
  }
  const auto folder = std::filesystem::path(::testing::TempDir()) / "gpgstack_soak_report";
  std::filesystem::remove_all(folder);
  const auto processes = read_process_samples(samples_file().string());
  const SoakFigures f =
      write_soak_report(core, processes, {.warmup_s = 600, .title = "test"}, folder);
  EXPECT_EQ(f.world_states, 150u);
  EXPECT_EQ(f.plans, 150u);
  EXPECT_EQ(f.solved, 150u);
  EXPECT_EQ(f.late, 1u);
  EXPECT_NEAR(f.e2e_max_ms, 250.0, 1e-3);
  EXPECT_NEAR(f.solve_p99_ms, 1.5, 1e-6);
  EXPECT_NEAR(f.max_growth_mb_per_hour, 1.0, 1e-6);
  EXPECT_EQ(f.reliable_delivery_lost, 3.0);  // 2 plans, 1 telemetry message
  EXPECT_EQ(f.reliable_samples_lost, 0.0);
  EXPECT_EQ(f.superseded, 1.0);  // the estimates reader's overflow
  EXPECT_EQ(f.best_effort_samples_lost, 5.0);
  ASSERT_EQ(f.e2e_and_solve_p99_ms.count("red"), 1u);
  EXPECT_NEAR(f.e2e_and_solve_p99_ms.at("red").first, 2.0, 1e-3);
  EXPECT_NEAR(f.e2e_and_solve_p99_ms.at("red").second, 1.5, 1e-6);

  const std::string md = read(folder / "soak-report.md");
  EXPECT_NE(md.find("| red | 150 | 150 | 0 | 0 | 1 | 0 |"), std::string::npos) << md;
  // Per minute: 60, 60 and 30 plans; the late one in minute 1.
  EXPECT_NE(md.find("| 0 | red | 60 | 2.00 | 2.00 | 2.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | red | 60 | 2.00 | 250.00 | 250.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | red | 30 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| planner | 0.3 |"), std::string::npos) << md;

  EXPECT_NE(md.find("| plan | planner/red | 152 | 150 | 2 |"), std::string::npos) << md;
  // Each plan's end to end minus its solve: 0.5 ms, and 248.5 ms for the late one.
  EXPECT_NE(md.find("| end to end minus solve (each solved plan) | red | 150 | 0.50 | 0.50 | "
                    "248.50 | 248.50 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| telemetry (sequence numbers) | planner/red | 4 | 3 | 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| planner/red | samples_lost/gpgstack/world_state | 5 |"), std::string::npos)
      << md;

  const std::string yaml = read(folder / "soak-figures.yaml");
  EXPECT_NE(yaml.find("late: 1"), std::string::npos) << yaml;

  // The memory plot: one polyline per process, 121 points each.
  const auto memory = plots::testing::polylines(read(folder / "memory.svg"));
  ASSERT_EQ(memory.size(), 2u);
  EXPECT_EQ(memory[0].size(), 121u);
  EXPECT_EQ(memory[1].size(), 121u);
  // The latency plot: every plan, then the three per-minute p99 points.
  const auto latency = plots::testing::polylines(read(folder / "latency.svg"));
  ASSERT_EQ(latency.size(), 2u);
  EXPECT_EQ(latency[0].size(), 150u);
  EXPECT_EQ(latency[1].size(), 3u);
}

TEST(SoakReport, TheCheckNamesEveryThresholdExceededAndPassesWithinThem) {
  SoakFigures f;
  f.plans = 300;
  f.e2e_and_solve_p99_ms = {{"red", {4.0, 1.5}}, {"yellow", {3.0, 1.5}}};
  f.max_growth_mb = 1.2;
  f.reliable_delivery_lost = 2;
  f.deadline_misses = 1;
  const std::vector<std::string> failed = check_soak(f, SoakThresholds{});
  ASSERT_EQ(failed.size(), 4u);
  EXPECT_EQ(failed[0], "1 deadline misses (limit 0)");
  EXPECT_EQ(failed[1],
            "red: end-to-end p99 4.00 ms of its solved plans exceeds their solve p99 1.50 ms + "
            "2.00 ms");
  EXPECT_EQ(failed[2], "resident memory grew by 1.200 MB after the warm-up (limit 1.000 MB)");
  EXPECT_EQ(failed[3],
            "2 samples lost on reliable topics (2 not delivered to telemetry, 0 reported lost by "
            "readers; limit 0)");
  EXPECT_TRUE(check_soak(f, {.max_deadline_misses = 1,
                             .max_e2e_p99_over_solve_p99_ms = 2.5,
                             .max_growth_mb = 1.5,
                             .max_reliable_lost = 2})
                  .empty());
  EXPECT_EQ(check_soak(SoakFigures{}, SoakThresholds{}).front(), "0 plans received, fewer than 1");
}

}  // namespace
}  // namespace gpgstack::telemetry
