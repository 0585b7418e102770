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
  double samples_lost = 0;  ///< the services' sample-lost figures, summed
};

/// Writes soak-report.md, soak-figures.yaml, latency.svg and memory.svg into
/// `folder` (created); returns the figures.
SoakFigures write_soak_report(const TelemetryCore& core,
                              const std::map<std::string, ProcessSeries>& processes,
                              const SoakReportOptions& options,
                              const std::filesystem::path& folder);

}  // namespace gpgstack::telemetry
