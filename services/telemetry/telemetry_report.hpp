#pragma once
// The telemetry service's end-of-run report, written into one folder:
//   report.txt         the tables: plan outcomes, every hop's latency percentiles,
//                      solve and learning times, the services' last figures
//   latency.yaml       the same figures for programs (the latency benchmark reads it)
//   latency.svg        end-to-end latency and solve time over the run
//   trajectories.svg   every vehicle's path in the last run
#include "telemetry_core.hpp"

#include <string>

namespace gpgstack::telemetry {

struct ReportContext {
  std::string scenario;  ///< the scenario's name, or empty
  std::uint64_t records_written = 0;
};

/// The tables of report.txt.
std::string report_text(const TelemetryCore& core, const ReportContext& context);
/// latency.yaml.
std::string report_yaml(const TelemetryCore& core, const ReportContext& context);
/// latency.svg: one series per vehicle for world_state_to_plan and for the solve time.
std::string latency_svg(const TelemetryCore& core);
/// trajectories.svg: one series per vehicle, px against py, equal axes.
std::string trajectories_svg(const TelemetryCore& core, const std::string& scenario);

/// Writes the four files into `dir` (created when missing); throws
/// std::runtime_error naming the file that cannot be written.
void write_report(const std::string& dir, const TelemetryCore& core, const ReportContext& context);

}  // namespace gpgstack::telemetry
