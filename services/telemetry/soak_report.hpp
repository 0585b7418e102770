#pragma once
// The report of a soak run (deploy/soak.sh): from telemetry's record of every
// message and the /proc samples of every process, per-hop and end-to-end latency
// percentiles over the whole run and per minute, deadline outcomes, solve and
// learning times, CPU and resident memory of every process with its growth per
// hour after a warm-up, the services' refusal and loss counters, and SVG plots
// of latency and memory over time.
#include "process_samples.hpp"
#include "telemetry_core.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gpgstack::telemetry {

struct SoakReportOptions {
  double warmup_s = 60.0;  ///< memory growth is measured after this
  std::string title = "soak";
};

/// The figures a soak's thresholds are checked against (also written as YAML).
struct SoakFigures {
  double duration_s = 0;
  std::uint64_t world_states = 0;
  std::uint64_t plans = 0, solved = 0, shifted = 0, safe_stops = 0, late = 0;
  double deadline_misses = 0;  ///< the planners' own count (figure deadline_misses)
  double e2e_p99_ms = 0, e2e_max_ms = 0, solve_p99_ms = 0;
  double max_growth_mb_per_hour = 0, max_growth_mb = 0;  ///< over the processes
  /// Reliable topics, written by their writers but not received by telemetry:
  /// plans and estimates (the writers' `written` figures against the record) and
  /// telemetry messages (gaps in each service's sequence numbers).
  double reliable_delivery_lost = 0;
  /// Reliable topics: samples DDS reports lost, as the readers of every service
  /// count them.
  double reliable_samples_lost = 0;
  double best_effort_samples_lost = 0;  ///< the same on the (best-effort) world state topic
  /// Samples a service's reader queue dropped for a newer one while the service
  /// was busy (the `overflowed/<topic>` figures). Not a loss: only the newest plan
  /// or estimate counts, as a keep-last-1 DDS history would have kept it. An
  /// example: the learner's resends of an estimate while perception waits for a
  /// cold-started planner's first plan of an episode.
  double superseded = 0;
  double rejected = 0;  ///< samples refused at the readers' edge
  /// Per planner: its end-to-end p99 and its solve-time p99 over the same plans,
  /// its solved ones, ms. (A fallback published after a refused solve counts end
  /// to end with that solve's time but has no solve time of its own: over all
  /// plans the two p99s would be of different plans.)
  std::map<std::string, std::pair<double, double>> e2e_and_solve_p99_ms;
};

/// The thresholds of a soak that passes (#13's short soak); defaults as there.
struct SoakThresholds {
  double max_deadline_misses = 0;
  /// Each planner's end-to-end p99 at most its solve-time p99 plus this.
  double max_e2e_p99_over_solve_p99_ms = 2.0;
  double max_growth_mb = 1.0;    ///< resident memory of any process after the warm-up
  double max_reliable_lost = 0;  ///< delivery and reader losses on the reliable topics
  std::uint64_t min_plans = 1;   ///< a soak that planned nothing passes nothing
};

/// Each threshold `f` exceeds, as a sentence naming the figure and the limit;
/// empty when the soak passes.
std::vector<std::string> check_soak(const SoakFigures& f, const SoakThresholds& t);

/// Writes soak-report.md, soak-figures.yaml, latency.svg and memory.svg into
/// `folder` (created); returns the figures.
SoakFigures write_soak_report(const TelemetryCore& core,
                              const std::map<std::string, ProcessSeries>& processes,
                              const SoakReportOptions& options,
                              const std::filesystem::path& folder);

}  // namespace gpgstack::telemetry
