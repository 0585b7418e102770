#include "gpgstack/service/service_options.hpp"

#include "gpgstack/service/notifier.hpp"

#include "gpgstack/service/realtime_setup.hpp"

#include <spdlog/sinks/stdout_sinks.h>

#include <pthread.h>

#include <filesystem>
#include <stdexcept>

namespace gpgstack::service {

void add_service_options(CLI::App& app, ServiceCommandLine& options) {
  app.add_option("--config", options.config_file, "the service's YAML parameters")
      ->check(CLI::ExistingFile);
  transport::add_dds_options(app, options.dds);
  app.add_option("--domain", options.domain, "DDS domain id (overrides --dds-config)")
      ->check(CLI::Range(0, 232));
  app.add_option("--log-level", options.log_level, "log level")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.add_option("--nice", options.nice, "nice value of the process (-20 … 19)")
      ->check(CLI::Range(-20, 19));
}

transport::ParticipantConfig participant_config(const ServiceCommandLine& options,
                                                const std::string& service,
                                                const std::string& default_identity) {
  transport::ParticipantConfig config =
      transport::participant_config(options.dds, service, default_identity);
  if (options.domain) config.domain_id = *options.domain;
  if (std::string e = config.check(); !e.empty()) throw std::invalid_argument(e);
  return config;
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& service, const std::string& level) {
  auto logger =
      std::make_shared<spdlog::logger>(service, std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e [%n] %l: %v");
  logger->set_level(spdlog::level::from_str(level));
  logger->flush_on(spdlog::level::trace);
  spdlog::set_default_logger(logger);  // the transport's lines carry the service's name
  return logger;
}

int run_with_participant(const ServiceCommandLine& options, const std::string& service,
                         spdlog::logger& log,
                         const std::function<int(transport::Participant&)>& body,
                         const std::string& default_identity, int realtime_priority) {
  const auto log_setup = [&log](const SetupResult& r) {
    r.ok ? log.info("{}", r.message) : log.warn("{}", r.message);
  };
  if (options.nice) log_setup(set_nice(*options.nice));
  if (realtime_priority > 0) {
    SetupResult r = set_realtime_priority(pthread_self(), realtime_priority);
    if (r.ok) r.message += " for the process's threads, DDS's included";
    log_setup(r);
    Notifier::instance().event(r.ok ? "scheduling fifo " + std::to_string(realtime_priority)
                                    : std::string("scheduling normal refused"));
  }
  try {
    transport::ParticipantConfig config = participant_config(options, service, default_identity);
    // Security events are logged as they come: Fast DDS's authentication results
    // (Cyclone's failures are in its own log lines already).
    config.on_event = [&log](const transport::Event& e) {
      if (e.kind == transport::EventKind::PeerUnauthorized)
        log.warn("DDS Security: participant {} failed authentication ({} so far)", e.detail,
                 e.total_count);
      else if (e.kind == transport::EventKind::PeerAuthorized)
        log.info("DDS Security: participant {} authenticated", e.detail);
    };
    auto participant = transport::Participant::create(config);
    log.info("DDS: {} on domain {}{}", transport::to_string(participant->vendor()),
             participant->config().domain_id,
             participant->secure() ? ", secure as '" + config.security->identity + "'" : "");
    Notifier::instance().event(
        "participant " + std::string(transport::to_string(participant->vendor())) + " " +
        (participant->secure() ? "secure " + config.security->identity : std::string("open")));
    const int code = body(*participant);
    log.info("shutting down (exit {})", code);
    return code;
  } catch (const std::invalid_argument& e) {
    log.error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log.error("{}", e.what());
    return 1;
  }
}

std::string relative_to(const std::string& config_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || config_file.empty()) return path;
  return (std::filesystem::path(config_file).parent_path() / p).lexically_normal().string();
}

}  // namespace gpgstack::service
