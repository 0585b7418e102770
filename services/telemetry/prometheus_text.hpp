#pragma once
// The telemetry service's figures in the Prometheus text exposition format
// (version 0.0.4), as served on /metrics:
//
//   gpgstack_latency_seconds{hop,vehicle,quantile}  summary of every hop (telemetry_core.hpp)
//   gpgstack_solve_seconds{vehicle,quantile}        solve time of solved plans
//   gpgstack_solve_iterations{vehicle,quantile}     inner iterations of those solves
//   gpgstack_learning_seconds{vehicle,quantile}     learning update time
//   gpgstack_plans_total{vehicle,status}            plans by outcome (solved, shifted, ...)
//   gpgstack_plans_late_total{vehicle}              received after the deadline
//   gpgstack_world_states_total                     distinct world states
//   gpgstack_messages_received_total{topic}         what telemetry received
//   gpgstack_messages_rejected_total{topic}         dropped at the edge (bad samples)
//   gpgstack_samples_lost_total{topic}              DDS-reported losses
//   gpgstack_service_figure{service,figure}         every figure services publish
//   gpgstack_telemetry_uptime_seconds
//
// Summaries' quantiles are over the newest `window` samples of each series (nearest
// rank), their _sum and _count over the whole run, as Prometheus summaries are.
#include "telemetry_core.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gpgstack::telemetry {

/// Counters of one of telemetry's DDS readers.
struct ReaderCounters {
  std::string topic;
  std::int64_t rejected = 0, samples_lost = 0, foreign = 0;
};

std::string render_prometheus(const TelemetryCore& core, const std::vector<ReaderCounters>& readers,
                              double uptime_s, std::size_t window);

/// `text` as a label value: backslash, double quote and newline escaped.
std::string escape_label(const std::string& text);

}  // namespace gpgstack::telemetry
