// The telemetry service's measurements and outputs, driven with hand-made
// messages: percentiles, hop latencies from the stamps, outcome counts and
// repeats, the Prometheus exposition, and the report with its plots (the chart
// itself is libs/plots' and tested there).
#include "telemetry_core.hpp"
#include "latency_series.hpp"
#include "prometheus_text.hpp"
#include "telemetry_config.hpp"
#include "telemetry_report.hpp"

#include "gpgstack/config/config_error.hpp"

#include "gpgstack/plots/svg_points.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace gpgstack::telemetry {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

messages::WorldState world(std::uint64_t cycle, std::int64_t stamp_ns) {
  messages::WorldState w;
  w.cycle = cycle;
  w.stamp_ns = stamp_ns;
  w.vehicles = {{.id = 0, .role = messages::VehicleRole::Autonomous, .px = 1.0 * cycle, .py = 0.5},
                {.id = 1, .role = messages::VehicleRole::Human, .px = 2.0 * cycle, .py = -0.5}};
  return w;
}

messages::Plan plan(int vehicle, std::uint64_t cycle, std::int64_t world_stamp, std::int64_t stamp,
                    messages::PlanStatus status, double solve_ms) {
  messages::Plan p;
  p.vehicle_id = vehicle;
  p.cycle = cycle;
  p.world_stamp_ns = world_stamp;
  p.stamp_ns = stamp;
  p.status = status;
  p.solver.solve_time_ms = solve_ms;
  p.solver.inner_iterations = 7;
  return p;
}

records::RecordEntry entry(std::int64_t receive_ns, records::Message m) {
  return {receive_ns, "topic", std::move(m)};
}

TEST(LatencySeries, NearestRankPercentilesOfOneToHundred) {
  LatencySeries s;
  for (int i = 100; i >= 1; --i) s.add(0.0, i);
  const Percentiles p = s.percentiles();
  EXPECT_EQ(p.count, 100u);
  EXPECT_DOUBLE_EQ(p.p50, 50);
  EXPECT_DOUBLE_EQ(p.p90, 90);
  EXPECT_DOUBLE_EQ(p.p99, 99);
  EXPECT_DOUBLE_EQ(p.p999, 100);
  EXPECT_DOUBLE_EQ(p.max, 100);
  EXPECT_DOUBLE_EQ(p.mean, 50.5);
  EXPECT_FALSE(p.capped);
}

TEST(LatencySeries, BeyondItsCapacityCountsSumAndMaximumStayExactAndTheNewestAreKept) {
  LatencySeries s(100);
  s.preallocate();
  const LatencySeries::Sample* storage = s.samples().data();
  for (int i = 1; i <= 1000; ++i) s.add(i, i);
  const Percentiles p = s.percentiles();
  EXPECT_EQ(p.count, 1000u);
  EXPECT_GE(p.kept, 50u);
  EXPECT_LE(p.kept, 100u);
  EXPECT_TRUE(p.capped);
  EXPECT_DOUBLE_EQ(p.max, 1000);
  EXPECT_DOUBLE_EQ(p.sum, 500500);
  EXPECT_GE(p.p99, 990);  // of the kept, newest samples, and the report says so
  EXPECT_EQ(s.samples().back().value_ms, 1000.0f);
  EXPECT_TRUE(std::is_sorted(s.samples().begin(), s.samples().end(),
                             [](const auto& a, const auto& b) { return a.time_s < b.time_s; }));
  EXPECT_EQ(s.samples().data(), storage) << "the series reallocated: it would grow";
}

TEST(LatencySeries, RecentPercentilesFollowThePresentWhileCountsCoverTheRun) {
  LatencySeries s;
  for (int i = 1; i <= 1000; ++i) s.add(i, i <= 900 ? 1.0 : 50.0);  // slow at the end
  const Percentiles recent = s.recent_percentiles(100);
  EXPECT_DOUBLE_EQ(recent.p50, 50.0);
  EXPECT_EQ(recent.count, 1000u);
  EXPECT_EQ(recent.kept, 100u);
  EXPECT_DOUBLE_EQ(recent.sum, 900.0 + 100 * 50.0);
  EXPECT_DOUBLE_EQ(s.percentiles().p50, 1.0);
  EXPECT_DOUBLE_EQ(s.recent_percentiles(5000).p50, 1.0);  // a window beyond the samples: all
}

TEST(LatencySeries, EmptySeriesGivesZeros) {
  const Percentiles p = LatencySeries().percentiles();
  EXPECT_EQ(p.count, 0u);
  EXPECT_EQ(p.p99, 0);
}

class CoreTest : public ::testing::Test {
 protected:
  TelemetryCore core{{.deadline = std::chrono::milliseconds(200),
                      .max_samples = 1000,
                      .vehicle_names = {{0, "red"}, {1, "yellow"}}}};
};

TEST_F(CoreTest, HopLatenciesAreDifferencesOfTheStamps) {
  // World state stamped at t0, received 1 ms later; plan published at +30 ms,
  // received at +31.5 ms; estimate published at +12 ms, received at +13 ms.
  core.observe(entry(kT0 + 1 * kMs, world(0, kT0)));
  core.observe(entry(kT0 + 31 * kMs + kMs / 2,
                     plan(0, 0, kT0, kT0 + 30 * kMs, messages::PlanStatus::Solved, 25.0)));
  messages::ParameterEstimates e;
  e.estimator_id = 0;
  e.world_stamp_ns = kT0;
  e.stamp_ns = kT0 + 12 * kMs;
  e.learner.solve_time_ms = 4.0;
  core.observe(entry(kT0 + 13 * kMs, e));

  const auto value = [&](Hop hop, const std::string& who) {
    return core.hop(hop).at(who).percentiles().max;
  };
  EXPECT_NEAR(value(Hop::WorldStateTransit, "perception"), 1.0, 1e-6);
  EXPECT_NEAR(value(Hop::WorldStateToPlan, "red"), 31.5, 1e-6);
  EXPECT_NEAR(value(Hop::WorldStateToPlanPublish, "red"), 30.0, 1e-6);
  EXPECT_NEAR(value(Hop::PlanTransit, "red"), 1.5, 1e-6);
  EXPECT_NEAR(value(Hop::WorldStateToEstimates, "red"), 13.0, 1e-6);
  EXPECT_NEAR(value(Hop::EstimatesTransit, "red"), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(core.solve_ms().at("red").percentiles().max, 25.0);
  EXPECT_DOUBLE_EQ(core.learning_ms().at("red").percentiles().max, 4.0);
  EXPECT_NEAR(core.elapsed_s(), 0.012, 1e-9);  // first to last message received
}

TEST_F(CoreTest, OutcomesAreCountedOncePerCycleAndLatePlansByTheirArrival) {
  using S = messages::PlanStatus;
  for (std::uint64_t c = 0; c < 10; ++c) {
    const std::int64_t stamp = kT0 + static_cast<std::int64_t>(c) * 200 * kMs;
    core.observe(entry(stamp, world(c, stamp)));
    const S status = c % 5 == 4 ? S::FallbackShifted : (c == 8 ? S::SafeStop : S::Solved);
    // Cycle 7's plan arrives 250 ms after its state: late.
    const std::int64_t arrival = stamp + (c == 7 ? 250 : 20) * kMs;
    core.observe(entry(arrival, plan(0, c, stamp, arrival - kMs, status, 3.0)));
    if (c == 3) core.observe(entry(arrival + kMs, plan(0, c, stamp, arrival, status, 3.0)));
  }
  core.observe(entry(kT0 + 2 * kMs, world(9, kT0)));  // a lockstep resend
  const PlanOutcomes& o = core.outcomes().at("red");
  EXPECT_EQ(o.solved, 7u);
  EXPECT_EQ(o.shifted, 2u);  // cycles 4 and 9
  EXPECT_EQ(o.safe_stop, 1u);
  EXPECT_EQ(o.late, 1u);
  EXPECT_EQ(o.repeated, 1u);
  EXPECT_EQ(o.total(), 10u);
  EXPECT_EQ(core.world_states(), 10u);
  EXPECT_EQ(core.repeated_world_states(), 1u);
  EXPECT_EQ(core.hop(Hop::WorldStateToPlan).at("red").count(), 9u);  // not the safe stop
  EXPECT_EQ(core.solve_ms().at("red").count(), 7u);                  // solved plans only
  ASSERT_EQ(core.tracks().size(), 2u);
  EXPECT_EQ(core.tracks().at(1).points.size(), 10u);
  EXPECT_EQ(core.tracks().at(1).role, "human");
}

TEST_F(CoreTest, ANewRunRestartsTheTracksButNotTheCounts) {
  core.observe(entry(kT0, world(0, kT0)));
  core.observe(entry(kT0 + 200 * kMs, world(1, kT0 + 200 * kMs)));
  core.observe(entry(kT0 + 400 * kMs, world(0, kT0 + 400 * kMs)));
  EXPECT_EQ(core.tracks().at(0).points.size(), 1u);
  EXPECT_EQ(core.world_states(), 3u);
}

TEST_F(CoreTest, UnknownVehiclesAreNamedByTheirId) {
  core.observe(entry(kT0, plan(5, 0, kT0, kT0, messages::PlanStatus::Solved, 1.0)));
  EXPECT_EQ(core.outcomes().count("5"), 1u);
}

TEST_F(CoreTest, ServiceFiguresKeepTheirLastValues) {
  messages::Telemetry t{.service = "planner/red",
                        .sequence_number = 1,
                        .stamp_ns = kT0,
                        .figures = {{"deadline_misses", 2}, {"solve_ms", 1.5}}};
  core.observe(entry(kT0, t));
  t.figures = {{"deadline_misses", 3}};
  core.observe(entry(kT0 + kMs, t));
  EXPECT_EQ(core.figures().at("planner/red").at("deadline_misses"), 3);
  EXPECT_EQ(core.figures().at("planner/red").at("solve_ms"), 1.5);
}

TEST_F(CoreTest, PrometheusExpositionIsWellFormedAndCarriesTheFigures) {
  core.observe(entry(kT0 + kMs, world(0, kT0)));
  core.observe(
      entry(kT0 + 5 * kMs, plan(0, 0, kT0, kT0 + 4 * kMs, messages::PlanStatus::Solved, 2)));
  core.observe(
      entry(kT0 + 6 * kMs, messages::Telemetry{.service = "planner/\"red\"",
                                               .figures = {{"nan_figure", std::nan("")}}}));
  const std::string text = render_prometheus(core, {{"gpgstack/plan", 3, 1}}, 12.5, 3000);
  std::istringstream in(text);
  std::string line;
  std::set<std::string> typed;
  const std::regex sample(
      R"(^[a-zA-Z_:][a-zA-Z0-9_:]*(\{([a-zA-Z_][a-zA-Z0-9_]*="([^"\\]|\\.)*",?)*\})? (NaN|[+-]Inf|[-+0-9.eE]+)$)");
  int samples = 0;
  while (std::getline(in, line)) {
    if (line.rfind("# TYPE ", 0) == 0) {
      const std::string name = line.substr(7, line.find(' ', 7) - 7);
      EXPECT_TRUE(typed.insert(name).second) << "family typed twice: " << name;
      continue;
    }
    if (line.rfind("# HELP ", 0) == 0) continue;
    EXPECT_TRUE(std::regex_match(line, sample)) << "not a sample line: " << line;
    ++samples;
  }
  EXPECT_GT(samples, 20);
  EXPECT_NE(text.find("gpgstack_latency_seconds{hop=\"world_state_to_plan\",vehicle=\"red\","
                      "quantile=\"0.99\"} 0.005\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("gpgstack_plans_total{vehicle=\"red\",status=\"solved\"} 1\n"),
            std::string::npos);
  EXPECT_NE(text.find("gpgstack_messages_rejected_total{topic=\"gpgstack/plan\"} 3\n"),
            std::string::npos);
  EXPECT_NE(
      text.find(
          "gpgstack_service_figure{service=\"planner/\\\"red\\\"\",figure=\"nan_figure\"} NaN\n"),
      std::string::npos);
  EXPECT_NE(text.find("gpgstack_telemetry_uptime_seconds 12.5\n"), std::string::npos);
}

using plots::testing::polylines;

TEST_F(CoreTest, ReportHasTheTablesTheYamlAndTwoPlotsOfTheRun) {
  for (std::uint64_t c = 0; c < 20; ++c) {
    const std::int64_t stamp = kT0 + static_cast<std::int64_t>(c) * 200 * kMs;
    core.observe(entry(stamp + kMs, world(c, stamp)));
    core.observe(entry(stamp + 3 * kMs,
                       plan(0, c, stamp, stamp + 2 * kMs, messages::PlanStatus::Solved, 1.5)));
  }
  const std::string dir = ::testing::TempDir() + "/telemetry_report";
  write_report(dir, core, {.scenario = "merging", .records_written = 40});
  const YAML::Node yaml = YAML::LoadFile(dir + "/latency.yaml");
  EXPECT_EQ(yaml["world_states"].as<int>(), 20);
  EXPECT_EQ(yaml["plans"]["red"]["solved"].as<int>(), 20);
  EXPECT_NEAR(yaml["latency_ms"]["world_state_to_plan"]["red"]["p99"].as<double>(), 3.0, 1e-6);
  EXPECT_NEAR(yaml["solve_ms"]["red"]["max"].as<double>(), 1.5, 1e-9);
  std::ifstream text_file(dir + "/report.txt");
  const std::string text((std::istreambuf_iterator<char>(text_file)), {});
  EXPECT_NE(text.find("scenario merging"), std::string::npos);
  EXPECT_NE(text.find("world_state_to_plan"), std::string::npos) << text;
  std::ifstream latency_file(dir + "/latency.svg");
  const std::string latency((std::istreambuf_iterator<char>(latency_file)), {});
  const auto latency_lines = polylines(latency);
  ASSERT_EQ(latency_lines.size(), 2u);  // red's state → plan and red's solve time
  EXPECT_EQ(latency_lines[0].size(), 20u);
  std::ifstream tracks_file(dir + "/trajectories.svg");
  const std::string tracks((std::istreambuf_iterator<char>(tracks_file)), {});
  const auto track_lines = polylines(tracks);
  ASSERT_EQ(track_lines.size(), 2u);
  EXPECT_EQ(track_lines[1].size(), 20u);
  // yellow moves twice as far as red: its drawn path is twice as long.
  EXPECT_NEAR((track_lines[1].back()[0] - track_lines[1].front()[0]) /
                  (track_lines[0].back()[0] - track_lines[0].front()[0]),
              2.0, 1e-2);
  EXPECT_NE(tracks.find("yellow (human)"), std::string::npos);
}

TEST(TelemetryConfig, BadValuesAreRefusedWithFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "/telemetry-bad.yaml";
  {
    std::ofstream out(path);
    out << "http_port: 9464\nhttp_bind: localhost\n";
  }
  try {
    (void)load_telemetry_config(path);
    FAIL() << "accepted a host name as the bind address";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("http_bind 'localhost' is not an IPv4 address"),
              std::string::npos)
        << e.what();
  }
  {
    std::ofstream out(path);
    out << "http_port: 70000\n";
  }
  try {
    (void)load_telemetry_config(path);
    FAIL() << "accepted port 70000";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("http_port"), std::string::npos) << e.what();
  }
}

TEST(TelemetryCoreBounds, TenThousandServiceNamesKeepTheFirstSixtyFourAndCountTheRest) {
  // Before, each new service name cost about 9.4 kB for the rest of the run:
  // 10 000 names took telemetry from 25 to 118 MB and /metrics to 82 MB.
  TelemetryCore core({});
  for (int i = 0; i < 10000; ++i) {
    messages::Telemetry t{.service = std::string("svc").append(std::to_string(i)),
                          .sequence_number = 1,
                          .figures = {}};
    for (int f = 0; f < 64; ++f)
      t.figures.push_back(
          {.name = std::string("figure_").append(std::to_string(f)), .value = 1.0 * f});
    core.observe(entry(kT0 + i * kMs, t));
  }
  EXPECT_EQ(core.figures().size(), 64u);
  EXPECT_EQ(core.telemetry_gaps().size(), 64u);
  EXPECT_EQ(core.overflow().services, 10000u - 64u);
  // A known service still updates.
  messages::Telemetry again{
      .service = "svc3", .sequence_number = 2, .figures = {{.name = "figure_1", .value = 42.0}}};
  core.observe(entry(kT0, again));
  EXPECT_EQ(core.figures().at("svc3").at("figure_1"), 42.0);
  // /metrics is bounded with them: 64 services of 64 figures.
  const std::string text = render_prometheus(core, {}, 1.0, 100);
  EXPECT_LT(text.size(), 64u * 64u * 120u);
  EXPECT_NE(text.find("gpgstack_telemetry_overflow_total{kind=\"services\"} 9936"),
            std::string::npos);
}

TEST(TelemetryCoreBounds, FigureNamesPerServiceAndVehiclesAreBounded) {
  TelemetryCore::Options options;
  options.max_figures_per_service = 100;
  options.max_vehicles = 3;
  TelemetryCore core(options);
  for (int m = 0; m < 10; ++m) {  // ever new names from one service
    messages::Telemetry t{.service = "planner/red",
                          .sequence_number = static_cast<std::uint64_t>(m + 1),
                          .figures = {}};
    for (int f = 0; f < 64; ++f)
      t.figures.push_back(
          {.name = std::string("n").append(std::to_string(m * 64 + f)), .value = 0.0});
    core.observe(entry(kT0 + m * kMs, t));
  }
  EXPECT_EQ(core.figures().at("planner/red").size(), 100u);
  EXPECT_EQ(core.overflow().figures, 640u - 100u);
  for (int v = 0; v < 10; ++v)
    core.observe(
        entry(kT0 + v * kMs, plan(v, 1, kT0, kT0 + kMs, messages::PlanStatus::Solved, 1.0)));
  EXPECT_EQ(core.outcomes().size(), 3u);
  EXPECT_EQ(core.overflow().vehicles, 7u);
}

TEST(TelemetryCoreBounds, ALongRunsTrackIsThinnedNotDropped) {
  TelemetryCore::Options options;
  options.max_track_points = 1000;
  TelemetryCore core(options);
  for (std::uint64_t c = 0; c < 5000; ++c)
    core.observe(entry(kT0 + static_cast<std::int64_t>(c) * 200 * kMs, world(c, kT0)));
  const Track& car = core.tracks().at(0);
  EXPECT_LE(car.points.size(), 1000u);
  EXPECT_GE(car.points.size(), 500u);
  EXPECT_EQ(car.points.front()[0], 0.0);    // the start is kept
  EXPECT_EQ(car.points.back()[0], 4999.0);  // and the newest point
  EXPECT_GT(core.overflow().track_thinnings, 0u);
}

}  // namespace
}  // namespace gpgstack::telemetry
