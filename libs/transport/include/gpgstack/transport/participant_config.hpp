#pragma once
// What a participant is made with: vendor, domain, name, network and security. Plain
// settings, DDS-free (gpgstack_transport_config): config files (config_file.hpp) and
// command lines fill them in, Participant::create (participant.hpp) uses them.
#include "gpgstack/transport/events.hpp"
#include "gpgstack/transport/network_config.hpp"
#include "gpgstack/transport/security_config.hpp"
#include "gpgstack/transport/vendor.hpp"

#include <optional>
#include <string>

namespace gpgstack::transport {

struct ParticipantConfig {
  Vendor vendor = Vendor::CycloneDds;
  int domain_id = 0;  ///< 0 … 232 (the RTPS port mapping's limit)
  std::string name = "gpgstack";
  NetworkConfig network = NetworkConfig::loopback();
  /// DDS Security; absent: a plain participant.
  std::optional<SecurityConfig> security;
  /// The participant's own events (security); called on a DDS thread.
  EventHandler on_event;
  /// Empty when valid, else what is wrong, naming the field.
  std::string check() const;
};

}  // namespace gpgstack::transport
