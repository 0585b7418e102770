#include "telemetry_config.hpp"

#include <arpa/inet.h>

namespace gpgstack::telemetry {

const config::ParameterTable<TelemetryConfig>& telemetry_parameters() {
  using C = TelemetryConfig;
  static const config::ParameterTable<C> table =
      config::ParameterTable<C>()
          .text("scenario", &C::scenario,
                "the scenario file, relative to the config file: it names the vehicles in the "
                "summary, the metrics and the report (empty: vehicles are named by their id)")
          .text("http_bind", &C::http_bind,
                "the IPv4 address the Prometheus endpoint (/metrics) binds to, loopback by "
                "default; to expose it, that interface's own address (a wildcard is turned into "
                "a loopback bind once a DDS participant exists)")
          .integer("http_port", &C::http_port, -1, 65535,
                   "its TCP port; 0 picks a free one (logged), -1 serves no endpoint")
          .milliseconds("deadline_ms", &C::deadline, 1, 60000,
                        "a plan received later than this after its world state's stamp is late "
                        "(the planner's deadline)")
          .milliseconds("summary_period_ms", &C::summary_period, 100, 3600000,
                        "period of the live one-line summary in the log")
          .milliseconds("record_flush_ms", &C::record_flush_period, 10, 60000,
                        "the record reaches the file this often: a telemetry killed mid-run loses "
                        "at most this much of it")
          .integer("max_samples", &C::max_samples, 100, 100000000,
                   "latency samples kept per series for percentiles and plots, the newest, "
                   "preallocated (counts, sums and maxima stay exact beyond it)")
          .integer("metrics_window_samples", &C::metrics_window, 10, 100000000,
                   "the live figures (/metrics quantiles, the summary's p50 and p99) are over "
                   "the newest this many samples of each series; the report covers the run")
          .integer("processing_nice", &C::processing_nice, 0, 19,
                   "nice value of the thread that records and measures; arrivals are stamped "
                   "on the DDS threads before it, so it changes no measurement")
          .integer("arrival_priority", &C::arrival_priority, 0, 99,
                   "SCHED_FIFO priority of the DDS threads that stamp each message on arrival "
                   "(0: normal scheduling)")
          .text("record", &C::record, "record file of every message received; empty: none")
          .text("report_dir", &C::report_dir,
                "folder of the end-of-run report (report.txt, latency.yaml, latency.svg, "
                "trajectories.svg); empty: none");
  return table;
}

TelemetryConfig load_telemetry_config(const std::string& path) {
  return config::load_config(path, telemetry_parameters(), &check);
}

std::string check(const TelemetryConfig& c) {
  in_addr address{};
  if (inet_pton(AF_INET, c.http_bind.c_str(), &address) != 1)
    return "http_bind '" + c.http_bind + "' is not an IPv4 address";
  return {};
}

}  // namespace gpgstack::telemetry
