#pragma once
// What happens to an endpoint besides data: matches, missed deadlines, lost
// liveliness, incompatible QoS, and samples the edge rejected. Each reaches the
// endpoint's EventHandler (called on a DDS thread: keep it short) and a counter in
// its EndpointStatus.
#include <cstdint>
#include <functional>
#include <string>

namespace gpgstack::transport {

enum class EventKind {
  Matched,                   ///< current_count of matched peers changed
  OfferedDeadlineMissed,     ///< writer: did not write within its deadline
  RequestedDeadlineMissed,   ///< reader: nothing arrived within its deadline
  OfferedIncompatibleQos,    ///< writer: a reader asked for more than it offers
  RequestedIncompatibleQos,  ///< reader: a writer offers less than it asks for
  LivelinessLost,            ///< writer: failed its liveliness lease
  LivelinessChanged,         ///< reader: a writer became alive or not alive
  SampleLost,                ///< reader: DDS reports a lost sample
  MessageRejected,           ///< reader: a sample failed conversion or validation
  ForeignWriter,  ///< reader: a valid sample from a writer it does not accept (WriterTrust)
  // Participant events (Event::topic is empty), with DDS Security:
  PeerAuthorized,    ///< a remote participant passed authentication (Fast DDS reports it)
  PeerUnauthorized,  ///< a remote participant failed authentication (Fast DDS reports it)
  SecurityError,     ///< the vendor logged a security failure (Cyclone DDS only logs them)
};

const char* to_string(EventKind kind);

struct Event {
  EventKind kind = EventKind::Matched;
  std::string topic;
  std::int32_t total_count = 0;  ///< running total of this kind (current count for Matched)
  std::int32_t change = 0;       ///< change since the last event of this kind
  /// Incompatible QoS: the policy, e.g. "DEADLINE"; rejections: the reason.
  std::string detail;
};

using EventHandler = std::function<void(const Event&)>;

/// A snapshot of a participant's security counters (all zero without security).
struct SecurityStatus {
  std::int32_t authorized = 0;    ///< PeerAuthorized events
  std::int32_t unauthorized = 0;  ///< PeerUnauthorized events
  std::int32_t errors = 0;        ///< SecurityError events
  std::string last_unauthorized;  ///< the peer's GUID
  std::string last_error;         ///< the vendor's line
};

/// A snapshot of an endpoint's counters.
struct EndpointStatus {
  std::int32_t matched = 0;
  std::int32_t deadline_missed = 0;
  std::int32_t incompatible_qos = 0;
  std::string last_incompatible_policy;
  std::int32_t liveliness_lost = 0;     ///< writer
  std::int32_t liveliness_changes = 0;  ///< reader
  std::int32_t samples_lost = 0;
  std::int64_t written = 0;     ///< writer: samples handed to DDS
  std::int64_t refused = 0;     ///< writer: samples refused before DDS
  std::int64_t received = 0;    ///< reader: samples delivered to the caller
  std::int64_t rejected = 0;    ///< reader: samples dropped at the edge
  std::int64_t overflowed = 0;  ///< reader: oldest queued samples dropped
  std::string last_rejection;
  std::int64_t foreign = 0;         ///< reader: valid samples refused by WriterTrust
  std::string last_foreign_writer;  ///< the GUID of the last one's writer
};

}  // namespace gpgstack::transport
