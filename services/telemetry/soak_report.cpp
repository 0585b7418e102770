#include "soak_report.hpp"

#include "gpgstack/plots/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace gpgstack::telemetry {
namespace {

std::string fixed(double v, int digits = 2) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// Per minute of the run: a series of each minute's samples.
std::vector<LatencySeries> per_minute(const LatencySeries& s) {
  std::vector<LatencySeries> minutes;
  for (const LatencySeries::Sample& x : s.samples()) {
    const auto m = static_cast<std::size_t>(std::max(0.0f, x.time_s) / 60.0f);
    if (minutes.size() <= m) minutes.resize(m + 1);
    minutes[m].add(x.time_s, x.value_ms);
  }
  return minutes;
}

bool counts_a_loss_or_refusal(const std::string& name) {
  for (const char* w : {"lost", "refused", "rejected", "invalid", "dropped", "timeouts", "misses",
                        "late", "foreign"})
    if (name.find(w) != std::string::npos) return true;
  return false;
}

}  // namespace

SoakFigures write_soak_report(const TelemetryCore& core,
                              const std::map<std::string, ProcessSeries>& processes,
                              const SoakReportOptions& options,
                              const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  SoakFigures f;
  f.duration_s = core.elapsed_s();
  f.world_states = core.world_states();
  std::ostringstream md;
  md << "# Soak report: " << options.title << "\n\n";
  md << "- duration: " << fixed(f.duration_s, 1) << " s of messages; " << f.world_states
     << " world states\n";
  for (const auto& [service, figures] : core.figures())
    if (const auto e = figures.find("episodes"); e != figures.end())
      md << "- episodes (scenario restarts + 1): " << e->second << "\n";

  md << "\n## Deadline outcomes per planner\n\n| planner | plans | solved | shifted | safe stop | "
        "late | deadline misses (planner) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [who, o] : core.outcomes()) {
    double misses = 0;
    if (const auto it = core.figures().find("planner/" + who); it != core.figures().end())
      if (const auto m = it->second.find("deadline_misses"); m != it->second.end())
        misses = m->second;
    md << "| " << who << " | " << o.total() << " | " << o.solved << " | " << o.shifted << " | "
       << o.safe_stop << " | " << o.late << " | " << misses << " |\n";
    f.plans += o.total();
    f.solved += o.solved;
    f.shifted += o.shifted;
    f.safe_stops += o.safe_stop;
    f.late += o.late;
    f.deadline_misses += misses;
  }

  md << "\n## Latency over the whole run [ms]\n\n| hop | of | count | p50 | p90 | p99 | p99.9 | "
        "max "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t h = 0; h < kHopCount; ++h)
    for (const auto& [who, s] : core.hop(static_cast<Hop>(h))) {
      const Percentiles p = s.percentiles();
      md << "| " << hop_name(static_cast<Hop>(h)) << " | " << who << " | " << p.count << " | "
         << fixed(p.p50) << " | " << fixed(p.p90) << " | " << fixed(p.p99) << " | " << fixed(p.p999)
         << " | " << fixed(p.max) << " |\n";
      if (static_cast<Hop>(h) == Hop::WorldStateToPlan) {
        f.e2e_p99_ms = std::max(f.e2e_p99_ms, p.p99);
        f.e2e_max_ms = std::max(f.e2e_max_ms, p.max);
      }
    }

  md << "\n## End-to-end latency per minute (world state stamp → plan received) [ms]\n\n| minute "
        "| of | count | p50 | p99 | max |\n|---|---|---|---|---|---|\n";
  std::vector<plots::PlotSeries> latency;
  for (const auto& [who, s] : core.hop(Hop::WorldStateToPlan)) {
    plots::PlotSeries every{.name = who + ": state → plan"},
        p99{.name = who + ": p99 per minute", .dashed = true};
    for (const LatencySeries::Sample& x : s.samples()) {
      every.x.push_back(x.time_s);
      every.y.push_back(x.value_ms);
    }
    const std::vector<LatencySeries> minutes = per_minute(s);
    for (std::size_t m = 0; m < minutes.size(); ++m) {
      const Percentiles p = minutes[m].percentiles();
      if (p.count == 0) continue;
      md << "| " << m << " | " << who << " | " << p.count << " | " << fixed(p.p50) << " | "
         << fixed(p.p99) << " | " << fixed(p.max) << " |\n";
      p99.x.push_back(60.0 * static_cast<double>(m) + 30.0);
      p99.y.push_back(p.p99);
    }
    latency.push_back(std::move(every));
    latency.push_back(std::move(p99));
  }

  md << "\n## Solve and learning times [ms]\n\n| what | of | count | p50 | p99 | p99.9 | max "
        "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& [label, map] :
       {std::pair{"solve", &core.solve_ms()}, std::pair{"learning update", &core.learning_ms()}})
    for (const auto& [who, s] : *map) {
      const Percentiles p = s.percentiles();
      md << "| " << label << " | " << who << " | " << p.count << " | " << fixed(p.p50) << " | "
         << fixed(p.p99) << " | " << fixed(p.p999) << " | " << fixed(p.max) << " |\n";
      if (map == &core.solve_ms()) f.solve_p99_ms = std::max(f.solve_p99_ms, p.p99);
    }

  md << "\n## Processes (from /proc; growth after " << fixed(options.warmup_s, 0)
     << " s of warm-up)\n\n| process | CPU mean % | CPU max % | RSS after warm-up MB | RSS end "
        "MB | RSS max MB | growth MB/h | growth MB |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<plots::PlotSeries> memory;
  for (const auto& [name, s] : processes) {
    const ProcessFigures p = process_figures(s, options.warmup_s);
    md << "| " << name << " | " << fixed(p.cpu_percent_mean, 1) << " | "
       << fixed(p.cpu_percent_max, 1) << " | " << fixed(p.rss_mb_start) << " | "
       << fixed(p.rss_mb_end) << " | " << fixed(p.rss_mb_max) << " | "
       << fixed(p.growth_mb_per_hour, 3) << " | " << fixed(p.growth_mb, 3) << " |\n";
    f.max_growth_mb_per_hour = std::max(f.max_growth_mb_per_hour, p.growth_mb_per_hour);
    f.max_growth_mb = std::max(f.max_growth_mb, p.growth_mb);
    memory.push_back({.name = name, .x = s.time_s, .y = s.rss_mb});
  }

  md << "\n## Losses and refusals (each service's last figures)\n\n| service | figure | value "
        "|\n|---|---|---|\n";
  for (const auto& [service, figures] : core.figures())
    for (const auto& [name, value] : figures)
      if (counts_a_loss_or_refusal(name)) {
        md << "| " << service << " | " << name << " | " << value << " |\n";
        if (name.find("lost") != std::string::npos) f.samples_lost += value;
      }

  write_file(folder / "soak-report.md", md.str());
  std::ostringstream y;
  y << "# gpgstack-soak-report: the figures its thresholds are checked against\n"
    << "duration_s: " << f.duration_s << "\nworld_states: " << f.world_states
    << "\nplans: " << f.plans << "\nsolved: " << f.solved << "\nshifted: " << f.shifted
    << "\nsafe_stops: " << f.safe_stops << "\nlate: " << f.late
    << "\ndeadline_misses: " << f.deadline_misses << "\ne2e_p99_ms: " << f.e2e_p99_ms
    << "\ne2e_max_ms: " << f.e2e_max_ms << "\nsolve_p99_ms: " << f.solve_p99_ms
    << "\nmax_growth_mb_per_hour: " << f.max_growth_mb_per_hour
    << "\nmax_growth_mb: " << f.max_growth_mb << "\nsamples_lost: " << f.samples_lost << "\n";
  write_file(folder / "soak-figures.yaml", y.str());
  write_file(folder / "latency.svg",
             plots::line_chart_svg({.title = "Soak: end-to-end latency",
                                    .x_label = "time since the first message (s)",
                                    .y_label = "ms",
                                    .y_from_zero = true},
                                   latency));
  write_file(folder / "memory.svg",
             plots::line_chart_svg({.title = "Soak: resident memory per process",
                                    .x_label = "time since the soak started (s)",
                                    .y_label = "MB",
                                    .y_from_zero = true},
                                   memory));
  return f;
}

}  // namespace gpgstack::telemetry
