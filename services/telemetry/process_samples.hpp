#pragma once
// CPU time and resident memory of a run's processes over time, as deploy/soak.sh
// samples them from /proc (CSV: time_s,process,pid,cpu_s,rss_kb, one row per
// process per sample), and what a soak report says of them: CPU load, memory at
// the end, and memory growth per hour after a warm-up.
#include <map>
#include <string>
#include <vector>

namespace gpgstack::telemetry {

struct ProcessSeries {
  std::vector<double> time_s, cpu_s, rss_mb;
};

struct ProcessFigures {
  double cpu_percent_mean = 0;  ///< of one CPU, over the whole series
  double cpu_percent_max = 0;   ///< between two samples
  double rss_mb_start = 0;      ///< the first sample after the warm-up
  double rss_mb_end = 0, rss_mb_max = 0;
  /// Least-squares slope of RSS over time after the warm-up, MB per hour; and the
  /// plain difference last − first after it, MB.
  double growth_mb_per_hour = 0, growth_mb = 0;
};

/// Reads the CSV; throws std::runtime_error naming the file and line of a bad row.
std::map<std::string, ProcessSeries> read_process_samples(const std::string& path);

ProcessFigures process_figures(const ProcessSeries& s, double warmup_s);

}  // namespace gpgstack::telemetry
