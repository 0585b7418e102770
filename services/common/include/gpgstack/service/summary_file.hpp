#pragma once
// A service's summary file: what it counted, as YAML ("figure: value" lines whose
// schema is the service's counter tables, services/README.md), written at a
// clean stop for the launcher and the tests to read instead of its log.
#include <spdlog/logger.h>
#include <CLI/CLI.hpp>

#include <string>

namespace gpgstack::service {

/// Writes `text` to `path` whole: to PATH.tmp, then renamed, so that a reader
/// never sees half of it. A failure is logged as an error.
void write_summary(const std::string& path, const std::string& text, spdlog::logger& log);

/// --summary FILE (command line only).
inline void add_summary_option(CLI::App& app, std::string& file) {
  app.add_option("--summary", file,
                 "at a clean stop, write every figure it reported to telemetry (its counters, "
                 "services/README.md) to this YAML file (command line only)");
}

}  // namespace gpgstack::service
