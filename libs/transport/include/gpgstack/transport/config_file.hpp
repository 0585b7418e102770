#pragma once
// DDS settings from a file (config/dds/*.yaml):
//
//   dds:
//     vendor: cyclonedds      # or fastdds
//     domain_id: 0
//   network:                  # optional; every key defaults to loopback only
//     interfaces: [127.0.0.1]
//     peers: [127.0.0.1]
//     multicast: false
//     max_participants: 20
//   security:                 # optional: DDS Security (security_config.hpp)
//     fleet: ../../fleet-pki  # deploy/make-fleet-pki.sh's folder, relative to this file
//     identity: red           # optional; services default to their vehicle
//     domain_vendor: cyclonedds
#include "gpgstack/transport/participant_config.hpp"

#include <string>

namespace gpgstack::transport {

/// Throws config::ConfigError with "file:line: key: reason" for a bad file (unknown
/// keys included: a typo must not silently fall back to a default).
ParticipantConfig load_participant_config(const std::string& path);
/// The same from text; `origin` is the file it stands for: errors name it, and a
/// relative security.fleet is taken relative to its folder.
ParticipantConfig parse_participant_config(const std::string& yaml, const std::string& origin);

}  // namespace gpgstack::transport
