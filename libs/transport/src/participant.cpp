#include "gpgstack/transport/participant.hpp"

#include "cyclonedds/cyclone_participant.hpp"
#include "fastdds/fastdds_participant.hpp"
#include "gpgstack/transport/transport_error.hpp"
#include "loopback_bind_guard.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace gpgstack::transport {

std::unique_ptr<Participant> Participant::create(const ParticipantConfig& config) {
  if (std::string e = config.check(); !e.empty()) throw std::invalid_argument(e);
  if (config.network.loopback_only()) {
    detail::enable_loopback_bind_guard();
  } else if (detail::loopback_bind_guard_enabled()) {
    throw TransportError("participant '" + config.name +
                         "' has a non-loopback network config, but this process already runs "
                         "loopback-only participants: run it in its own process");
  }
  auto events = std::make_shared<detail::ParticipantEvents>(config.on_event);
  std::unique_ptr<detail::ParticipantBackend> backend;
  switch (config.vendor) {
    case Vendor::FastDds: backend = fastdds::make_participant(config, events); break;
    case Vendor::CycloneDds: backend = cyclonedds::make_participant(config, events); break;
  }
  std::string security = "plain";
  if (config.security && config.security->authenticated())
    security = "DDS Security as '" + config.security->identity + "' of fleet " +
               config.security->files().identity_ca;
  else if (config.security)
    security = "DDS Security domain, unauthenticated (no identity: unprotected topics only)";
  spdlog::info("transport: participant '{}' on {} domain {} ({}; {})", config.name,
               to_string(config.vendor), config.domain_id,
               config.network.loopback_only() ? "loopback only"
                                              : "network config with "
                                                "non-loopback addresses",
               security);
  return std::unique_ptr<Participant>(new Participant(config, events, std::move(backend)));
}

void Participant::check_endpoint(const std::string& topic, const Qos& qos) {
  // The characters both vendors accept (Cyclone refuses e.g. '-' and '.').
  const bool chars_ok = std::all_of(topic.begin(), topic.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/';
  });
  if (topic.empty() || topic.size() > 200 || !chars_ok ||
      std::isdigit(static_cast<unsigned char>(topic.front())))
    throw std::invalid_argument("topic name '" + topic +
                                "' must have 1 to 200 letters, digits, '_' or '/', and not "
                                "start with a digit");
  if (std::string e = qos.check(); !e.empty()) throw std::invalid_argument(e);
}

}  // namespace gpgstack::transport
