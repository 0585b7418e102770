#pragma once
// Where a participant may send and listen. The default is loopback only: the
// interface 127.0.0.1, no multicast, unicast discovery to 127.0.0.1. Both vendors
// otherwise announce themselves by multicast on every interface, so the backends
// build these settings into the participant in code; no environment variable or
// vendor XML file is consulted, and nothing but an explicit config file
// (config/dds/*.yaml, load_participant_config) can widen them.
#include <string>
#include <vector>

namespace gpgstack::transport {

/// Empty when `text` is a unicast IPv4 address, else why not.
std::string address_problem(const std::string& text);

struct NetworkConfig {
  /// IPv4 addresses of the interfaces DDS may use.
  std::vector<std::string> interfaces{"127.0.0.1"};
  /// Unicast discovery peers (IPv4 addresses).
  std::vector<std::string> peers{"127.0.0.1"};
  /// Multicast discovery and data; off in every default.
  bool multicast = false;
  /// Participants probed per peer address (Fast DDS maxInitialPeersRange, Cyclone
  /// MaxAutoParticipantIndex): the most DDS processes of one domain on one host.
  int max_participants = 20;

  static NetworkConfig loopback() { return {}; }
  /// True when no address outside 127.0.0.0/8 and no multicast is configured.
  bool loopback_only() const;
  /// Empty when valid, else what is wrong, naming the field.
  std::string check() const;
};

}  // namespace gpgstack::transport
