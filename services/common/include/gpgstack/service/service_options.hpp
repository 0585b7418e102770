#pragma once
// What every gpgstack service takes on its command line, as ROS 2 nodes take
// their parameters: a YAML config file (defaults in config/services/), CLI
// overrides of its keys, the DDS vendor and config, the domain and the log level.
//
//   --config FILE              the service's YAML parameters
//   --dds fastdds|cyclonedds   --dds-config FILE   --domain N
//   --log-level trace|debug|info|warn|error
//   --nice N                   the process's nice value, set before any thread starts
#include "gpgstack/transport/command_line.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace gpgstack::service {

struct ServiceCommandLine {
  std::string config_file;
  transport::DdsCommandLine dds;
  std::optional<int> domain;
  std::string log_level = "info";
  /// Nice value of the whole process (set before the DDS participant's threads
  /// exist, so they inherit it). deploy/launch.sh runs everything but the planner at
  /// a higher nice value: the planner's solve is the one with a deadline.
  std::optional<int> nice;
};

void add_service_options(CLI::App& app, ServiceCommandLine& options);

/// The participant config of the options (vendor, config file, then --domain),
/// named after the service; a secure config without an identity takes
/// `default_identity` (the service's vehicle). Throws std::invalid_argument for a
/// bad file or value.
transport::ParticipantConfig participant_config(const ServiceCommandLine& options,
                                                const std::string& service,
                                                const std::string& default_identity = {});

/// The service's logger: one line per event, "time [service] level: text", on
/// stderr, flushed at every line so that a launch script's log is complete.
std::shared_ptr<spdlog::logger> make_logger(const std::string& service, const std::string& level);

/// The part of every service's main after its config is read: applies --nice and,
/// when `realtime_priority` > 0, SCHED_FIFO at that priority (both before the
/// participant, so that the DDS threads it starts inherit them), creates the DDS
/// participant the options describe, logs it, and runs `body` with it. Returns
/// body's exit code; 2 when it (or the participant's config) throws
/// std::invalid_argument, 1 for any other exception, each logged.
int run_with_participant(const ServiceCommandLine& options, const std::string& service,
                         spdlog::logger& log,
                         const std::function<int(transport::Participant&)>& body,
                         const std::string& default_identity = {}, int realtime_priority = 0);

/// `path` as given when absolute, else relative to the folder of `config_file`
/// (a config names its scenario relative to itself, wherever it is run from).
std::string relative_to(const std::string& config_file, const std::string& path);

}  // namespace gpgstack::service
