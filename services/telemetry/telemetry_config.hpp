#pragma once
// The telemetry service's parameters (config/services/telemetry.yaml), each
// declared once in telemetry_parameters(): key, command-line option, range and
// meaning.
#include "gpgstack/config/parameter_table.hpp"

#include <chrono>
#include <cstddef>
#include <string>

namespace gpgstack::telemetry {

struct TelemetryConfig {
  std::string scenario = "../scenarios/merging.yaml";
  std::string http_bind = "127.0.0.1";
  int http_port = 9464;
  std::chrono::milliseconds deadline{200};
  std::chrono::milliseconds summary_period{5000};
  int arrival_priority = 0;
  std::chrono::milliseconds record_flush_period{200};
  std::size_t max_samples = 20000;
  std::size_t metrics_window = 3000;
  int processing_nice = 10;
  std::string record;
  std::string report_dir;
};

/// Every parameter of the telemetry config file, declared once.
const config::ParameterTable<TelemetryConfig>& telemetry_parameters();

/// Empty when the values fit together, else what does not.
std::string check(const TelemetryConfig& config);

/// Reads a telemetry config; throws config::ConfigError "file:line: key: reason".
TelemetryConfig load_telemetry_config(const std::string& path);

}  // namespace gpgstack::telemetry
