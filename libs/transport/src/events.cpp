#include "gpgstack/transport/events.hpp"

namespace gpgstack::transport {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::Matched: return "matched";
    case EventKind::OfferedDeadlineMissed: return "offered deadline missed";
    case EventKind::RequestedDeadlineMissed: return "requested deadline missed";
    case EventKind::OfferedIncompatibleQos: return "offered incompatible QoS";
    case EventKind::RequestedIncompatibleQos: return "requested incompatible QoS";
    case EventKind::LivelinessLost: return "liveliness lost";
    case EventKind::LivelinessChanged: return "liveliness changed";
    case EventKind::SampleLost: return "sample lost";
    case EventKind::MessageRejected: return "message rejected";
    case EventKind::ForeignWriter: return "foreign writer";
    case EventKind::PeerAuthorized: return "peer authorized";
    case EventKind::PeerUnauthorized: return "peer unauthorized";
    case EventKind::SecurityError: return "security error";
  }
  return "unknown";
}

}  // namespace gpgstack::transport
