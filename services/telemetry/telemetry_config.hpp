#pragma once
// The telemetry service's parameters (config/services/telemetry.yaml), each a key of
// the file and a command-line override of the same name.
#include <chrono>
#include <cstddef>
#include <string>

namespace gpgstack::telemetry {

struct TelemetryConfig {
  /// The scenario file, relative to the config file: it names the vehicles in the
  /// summary, the metrics and the report. Empty: vehicles are named by their id.
  std::string scenario = "../scenarios/merging.yaml";
  /// Address the Prometheus endpoint (/metrics) binds to. Loopback by default. To
  /// expose it on a vehicle's network, give that interface's own address (a
  /// wildcard 0.0.0.0 is turned into a loopback bind by the transport's bind guard
  /// once a DDS participant exists), or put a reverse proxy in front of it.
  std::string http_bind = "127.0.0.1";
  /// Its TCP port; 0 picks a free one (logged), −1 serves no endpoint.
  int http_port = 9464;
  /// A plan received later than this after its world state's stamp is counted late
  /// (the planner's deadline, config/services/planner.yaml).
  std::chrono::milliseconds deadline{200};
  /// Period of the live one-line summary in the log.
  std::chrono::milliseconds summary_period{5000};
  /// SCHED_FIFO priority of the DDS threads, which stamp each message on arrival,
  /// so that the measured latency is the system's, not telemetry's own wait for a
  /// CPU; the processing thread stays at normal scheduling (processing_nice).
  /// 0: normal scheduling for all.
  int arrival_priority = 0;
  /// The record is flushed to the file this often, so that a telemetry killed
  /// mid-run (kill -9, power) loses at most this much of it.
  std::chrono::milliseconds record_flush_period{200};
  /// Latency samples kept per series for percentiles and plots, the newest (counts,
  /// sums and maxima stay exact beyond it; the report says when a series was
  /// capped). Taken at once (8 B each): telemetry's memory does not grow with the run.
  std::size_t max_samples = 20000;
  /// The live figures (/metrics quantiles, the summary line's p50 and p99) are over
  /// the newest this many samples of each series (3000: 10 min at 5 Hz); counts,
  /// sums and maxima, and the end-of-run report, cover the whole run.
  std::size_t metrics_window = 3000;
  /// Nice value of the thread that records and measures (0 … 19). Messages are
  /// stamped on arrival by the DDS threads, which keep the process's priority, so a
  /// high value here changes no measurement: it keeps telemetry's own work from
  /// delaying the planners it measures.
  int processing_nice = 10;
  /// Record file of every message received; empty: none.
  std::string record;
  /// Folder for the report written at the end (report.txt, latency.yaml,
  /// latency.svg, trajectories.svg); empty: none.
  std::string report_dir;
};

/// Empty when the values fit together, else what does not.
std::string check(const TelemetryConfig& config);

/// Reads a telemetry config; throws config::ConfigError "file:line: key: reason".
TelemetryConfig load_telemetry_config(const std::string& path);

}  // namespace gpgstack::telemetry
