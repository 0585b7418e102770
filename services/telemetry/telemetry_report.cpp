#include "telemetry_report.hpp"

#include "gpgstack/plots/line_chart.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace gpgstack::telemetry {
namespace {

using plots::PlotSeries;

std::string format(const char* pattern, auto... values) {
  char line[256];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

std::string percentile_row(const std::string& what, const std::string& who, const Percentiles& p) {
  return format("%-28s %-12s %7llu %8.3f %8.3f %8.3f %8.3f %8.3f%s\n", what.c_str(), who.c_str(),
                static_cast<unsigned long long>(p.count), p.p50, p.p90, p.p99, p.p999, p.max,
                p.capped ? "  (percentiles of the newest samples only)" : "");
}

void emit_percentiles(YAML::Emitter& out, const Percentiles& p) {
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "count" << YAML::Value << p.count;
  out << YAML::Key << "mean" << YAML::Value << p.mean;
  out << YAML::Key << "p50" << YAML::Value << p.p50;
  out << YAML::Key << "p90" << YAML::Value << p.p90;
  out << YAML::Key << "p99" << YAML::Value << p.p99;
  out << YAML::Key << "p999" << YAML::Value << p.p999;
  out << YAML::Key << "max" << YAML::Value << p.max;
  out << YAML::Key << "capped" << YAML::Value << p.capped;
  out << YAML::EndMap;
}

void emit_series(YAML::Emitter& out, const std::string& key,
                 const std::map<std::string, LatencySeries>& series) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (const auto& [who, s] : series) {
    out << YAML::Key << who << YAML::Value;
    emit_percentiles(out, s.percentiles());
  }
  out << YAML::EndMap;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::string report_text(const TelemetryCore& core, const ReportContext& context) {
  std::string t = format(
      "gpgstack telemetry report: scenario %s, %.1f s, %llu world states, "
      "deadline %lld ms, %llu records written\n\n",
      context.scenario.empty() ? "(none)" : context.scenario.c_str(), core.elapsed_s(),
      static_cast<unsigned long long>(core.world_states()),
      static_cast<long long>(core.deadline().count()),
      static_cast<unsigned long long>(context.records_written));
  t += format("%-12s %8s %8s %10s %7s %6s %9s\n", "plans", "solved", "shifted", "safe stop",
              "failed", "late", "repeated");
  for (const auto& [who, o] : core.outcomes())
    t += format(
        "%-12s %8llu %8llu %10llu %7llu %6llu %9llu\n", who.c_str(),
        static_cast<unsigned long long>(o.solved), static_cast<unsigned long long>(o.shifted),
        static_cast<unsigned long long>(o.safe_stop), static_cast<unsigned long long>(o.failed),
        static_cast<unsigned long long>(o.late), static_cast<unsigned long long>(o.repeated));
  t += format("\n%-28s %-12s %7s %8s %8s %8s %8s %8s\n", "latency (ms)", "vehicle", "count", "p50",
              "p90", "p99", "p99.9", "max");
  for (std::size_t h = 0; h < kHopCount; ++h)
    for (const auto& [who, s] : core.hop(static_cast<Hop>(h)))
      t += percentile_row(hop_name(static_cast<Hop>(h)), who, s.percentiles());
  for (const auto& [who, s] : core.solve_ms())
    t += percentile_row("solve time", who, s.percentiles());
  for (const auto& [who, s] : core.solve_iterations())
    t += percentile_row("solve inner iterations", who, s.percentiles());
  for (const auto& [who, s] : core.learning_ms())
    t += percentile_row("learning update time", who, s.percentiles());
  for (const auto& [service, figures] : core.figures()) {
    t += "\n" + service + ":";
    int column = 0;
    for (const auto& [name, value] : figures)
      t += format("%s %s %g", column++ % 4 == 0 ? "\n " : ",", name.c_str(), value);
    t += "\n";
  }
  return t;
}

std::string report_yaml(const TelemetryCore& core, const ReportContext& context) {
  YAML::Emitter out;
  out << YAML::Comment("gpgstack-telemetry: latency and deadline figures of one run (ms)");
  out << YAML::BeginMap;
  out << YAML::Key << "scenario" << YAML::Value << context.scenario;
  out << YAML::Key << "duration_s" << YAML::Value << core.elapsed_s();
  out << YAML::Key << "deadline_ms" << YAML::Value << core.deadline().count();
  out << YAML::Key << "world_states" << YAML::Value << core.world_states();
  out << YAML::Key << "records_written" << YAML::Value << context.records_written;
  out << YAML::Key << "plans" << YAML::Value << YAML::BeginMap;
  for (const auto& [who, o] : core.outcomes()) {
    out << YAML::Key << who << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "solved" << YAML::Value << o.solved;
    out << YAML::Key << "shifted" << YAML::Value << o.shifted;
    out << YAML::Key << "safe_stop" << YAML::Value << o.safe_stop;
    out << YAML::Key << "failed" << YAML::Value << o.failed;
    out << YAML::Key << "late" << YAML::Value << o.late;
    out << YAML::Key << "repeated" << YAML::Value << o.repeated;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "latency_ms" << YAML::Value << YAML::BeginMap;
  for (std::size_t h = 0; h < kHopCount; ++h)
    emit_series(out, hop_name(static_cast<Hop>(h)), core.hop(static_cast<Hop>(h)));
  out << YAML::EndMap;
  emit_series(out, "solve_ms", core.solve_ms());
  emit_series(out, "solve_iterations", core.solve_iterations());
  emit_series(out, "learning_ms", core.learning_ms());
  out << YAML::Key << "figures" << YAML::Value << YAML::BeginMap;
  for (const auto& [service, figures] : core.figures()) {
    out << YAML::Key << service << YAML::Value << YAML::BeginMap;
    for (const auto& [name, value] : figures) out << YAML::Key << name << YAML::Value << value;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string latency_svg(const TelemetryCore& core) {
  std::vector<PlotSeries> series;
  const auto add = [&](const std::string& name, const LatencySeries& s, bool dashed) {
    PlotSeries p{.name = name, .dashed = dashed};
    for (const LatencySeries::Sample& sample : s.samples()) {
      p.x.push_back(sample.time_s);
      p.y.push_back(sample.value_ms);
    }
    series.push_back(std::move(p));
  };
  for (const auto& [who, s] : core.hop(Hop::WorldStateToPlan))
    add(who + ": state → plan", s, false);
  for (const auto& [who, s] : core.solve_ms()) add(who + ": solve", s, true);
  for (const auto& [who, s] : core.hop(Hop::WorldStateToEstimates))
    add(who + ": state → estimate", s, false);
  return plots::line_chart_svg({.title = "End-to-end latency and solve time",
                                .x_label = "time since the first message (s)",
                                .y_label = "ms",
                                .y_from_zero = true},
                               series);
}

std::string trajectories_svg(const TelemetryCore& core, const std::string& scenario) {
  std::vector<PlotSeries> series;
  for (const auto& [id, track] : core.tracks()) {
    PlotSeries p{
        core.vehicle_name(id) + " (" + track.role + ")", {}, {}, track.role == "obstacle", true};
    for (const auto& point : track.points) {
      p.x.push_back(point[0]);
      p.y.push_back(point[1]);
    }
    series.push_back(std::move(p));
  }
  return plots::line_chart_svg({.title = "Trajectories" + (scenario.empty() ? "" : ": " + scenario),
                                .x_label = "x (m)",
                                .y_label = "y (m)",
                                .height = 420,
                                .equal_aspect = true},
                               series);
}

void write_report(const std::string& dir, const TelemetryCore& core, const ReportContext& context) {
  const std::filesystem::path folder(dir);
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error)
    throw std::runtime_error("cannot create the report folder " + dir + ": " + error.message());
  write_file(folder / "report.txt", report_text(core, context));
  write_file(folder / "latency.yaml", report_yaml(core, context));
  write_file(folder / "latency.svg", latency_svg(core));
  write_file(folder / "trajectories.svg", trajectories_svg(core, context.scenario));
}

}  // namespace gpgstack::telemetry
