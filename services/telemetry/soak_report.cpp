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
  if (name.find("latency") != std::string::npos) return false;  // "late" in a time
  for (const char* w : {"lost", "refused", "rejected", "invalid", "dropped", "timeouts", "misses",
                        "late", "foreign", "overflowed", "failed"})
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
       {std::pair{"solve", &core.solve_ms()},
        std::pair{"end to end minus solve (each solved plan)", &core.overhead_ms()},
        std::pair{"learning update", &core.learning_ms()}})
    for (const auto& [who, s] : *map) {
      const Percentiles p = s.percentiles();
      md << "| " << label << " | " << who << " | " << p.count << " | " << fixed(p.p50) << " | "
         << fixed(p.p99) << " | " << fixed(p.p999) << " | " << fixed(p.max) << " |\n";
      if (map == &core.solve_ms()) {
        f.solve_p99_ms = std::max(f.solve_p99_ms, p.p99);
        f.e2e_and_solve_p99_ms[who].second = p.p99;
      }
    }
  // End to end of the solved plans only: each one's solve plus what it waited and
  // travelled (the two series are added together, plan by plan).
  for (const auto& [who, solve] : core.solve_ms()) {
    const auto overhead = core.overhead_ms().find(who);
    if (overhead == core.overhead_ms().end() ||
        overhead->second.samples().size() != solve.samples().size())
      continue;
    LatencySeries solved_e2e(solve.samples().size() + 1);
    for (std::size_t i = 0; i < solve.samples().size(); ++i)
      solved_e2e.add(solve.samples()[i].time_s,
                     static_cast<double>(solve.samples()[i].value_ms) +
                         static_cast<double>(overhead->second.samples()[i].value_ms));
    f.e2e_and_solve_p99_ms[who].first = solved_e2e.percentiles().p99;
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

  // What the reliable topics delivered to telemetry: each writer's own count of
  // new plans or estimates (resends not counted) against the new cycles that
  // reached the record, and each telemetry stream's sequence gaps.
  md << "\n## Delivery on the reliable topics (writer's count → telemetry's record)\n\n| "
        "topic | from | written | received | lost |\n|---|---|---|---|---|\n";
  const auto delivery = [&](const std::string& topic, const std::string& from, double written,
                            double received) {
    const double lost = std::max(0.0, written - received);
    md << "| " << topic << " | " << from << " | " << written << " | " << received << " | " << lost
       << " |\n";
    f.reliable_delivery_lost += lost;
  };
  const auto figure = [&](const std::string& service, const std::string& name) -> double {
    const auto s = core.figures().find(service);
    if (s == core.figures().end()) return 0.0;
    const auto v = s->second.find(name);
    return v != s->second.end() ? v->second : 0.0;
  };
  for (const auto& [who, o] : core.outcomes())
    delivery("plan", "planner/" + who, figure("planner/" + who, "plans_published"),
             static_cast<double>(o.total()));
  for (const auto& [who, n] : core.estimates_received())
    delivery("parameter estimates", "learner/" + who,
             figure("learner/" + who, "estimates_published"), static_cast<double>(n));
  for (const auto& [service, gaps] : core.telemetry_gaps()) {
    md << "| telemetry (sequence numbers) | " << service << " | " << gaps.received + gaps.missing
       << " | " << gaps.received << " | " << gaps.missing
       << (gaps.restarts ? " (" + std::to_string(gaps.restarts) + " restarts)" : "") << " |\n";
    f.reliable_delivery_lost += static_cast<double>(gaps.missing);
  }

  md << "\n## Losses and refusals (each service's last figures)\n\n";
  std::ostringstream nonzero;
  std::size_t counters = 0, zero = 0;
  for (const auto& [service, figures] : core.figures())
    for (const auto& [name, value] : figures)
      if (counts_a_loss_or_refusal(name)) {
        ++counters;
        if (value == 0.0)
          ++zero;
        else
          nonzero << "| " << service << " | " << name << " | " << value << " |\n";
        // The world state topic is the one best-effort topic (config/dds/README.md).
        const bool on_state_topic = name.find("world_state") != std::string::npos;
        if (name.rfind("samples_lost/", 0) == 0) {
          if (on_state_topic)
            f.best_effort_samples_lost += value;
          else
            f.reliable_samples_lost += value;
        }
        if (name.rfind("overflowed/", 0) == 0) f.superseded += value;
        if (name.rfind("rejected/", 0) == 0) f.rejected += value;
      }
  md << zero << " of the services' " << counters
     << " loss and refusal counters are 0 (samples lost, overflowed, rejected or refused per "
        "topic; invalid, stale or late states; timeouts; refused shared values)"
     << (zero == counters ? ".\n"
                          : "; the others:\n\n| service | figure | value |\n|---|---|---|\n")
     << nonzero.str();
  md << "\nOn the reliable topics: " << f.reliable_samples_lost
     << " samples reported lost by DDS at the services' readers; " << f.superseded
     << " superseded in a busy service's reader queue by a newer sample (not a loss: only the "
        "newest plan or estimate counts).\n";

  write_file(folder / "soak-report.md", md.str());
  std::ostringstream y;
  y << "# gpgstack-soak-report: the figures its thresholds are checked against\n"
    << "duration_s: " << f.duration_s << "\nworld_states: " << f.world_states
    << "\nplans: " << f.plans << "\nsolved: " << f.solved << "\nshifted: " << f.shifted
    << "\nsafe_stops: " << f.safe_stops << "\nlate: " << f.late
    << "\ndeadline_misses: " << f.deadline_misses << "\ne2e_p99_ms: " << f.e2e_p99_ms
    << "\ne2e_max_ms: " << f.e2e_max_ms << "\nsolve_p99_ms: " << f.solve_p99_ms
    << "\nmax_growth_mb_per_hour: " << f.max_growth_mb_per_hour
    << "\nmax_growth_mb: " << f.max_growth_mb
    << "\nreliable_delivery_lost: " << f.reliable_delivery_lost
    << "\nreliable_samples_lost: " << f.reliable_samples_lost
    << "\nbest_effort_samples_lost: " << f.best_effort_samples_lost
    << "\nsuperseded: " << f.superseded << "\nrejected: " << f.rejected << "\n";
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

std::vector<std::string> check_soak(const SoakFigures& f, const SoakThresholds& t) {
  std::vector<std::string> failed;
  if (f.plans < t.min_plans)
    failed.push_back(std::to_string(f.plans) + " plans received, fewer than " +
                     std::to_string(t.min_plans));
  if (f.deadline_misses > t.max_deadline_misses)
    failed.push_back(fixed(f.deadline_misses, 0) + " deadline misses (limit " +
                     fixed(t.max_deadline_misses, 0) + ")");
  for (const auto& [who, p] : f.e2e_and_solve_p99_ms)
    if (p.first > p.second + t.max_e2e_p99_over_solve_p99_ms)
      failed.push_back(who + ": end-to-end p99 " + fixed(p.first) +
                       " ms of its solved plans exceeds their solve p99 " + fixed(p.second) +
                       " ms + " + fixed(t.max_e2e_p99_over_solve_p99_ms) + " ms");
  if (f.max_growth_mb > t.max_growth_mb)
    failed.push_back("resident memory grew by " + fixed(f.max_growth_mb, 3) +
                     " MB after the warm-up (limit " + fixed(t.max_growth_mb, 3) + " MB)");
  const double lost = f.reliable_delivery_lost + f.reliable_samples_lost;
  if (lost > t.max_reliable_lost)
    failed.push_back(fixed(lost, 0) + " samples lost on reliable topics (" +
                     fixed(f.reliable_delivery_lost, 0) + " not delivered to telemetry, " +
                     fixed(f.reliable_samples_lost, 0) + " reported lost by readers; limit " +
                     fixed(t.max_reliable_lost, 0) + ")");
  return failed;
}

}  // namespace gpgstack::telemetry
