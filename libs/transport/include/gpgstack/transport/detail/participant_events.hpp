#pragma once
// A participant's own events (security: authentication results and the vendor's
// security failures), shared by the Participant and its vendor core: counted, then
// passed to the handler of ParticipantConfig::on_event on the vendor's thread.
#include "gpgstack/transport/events.hpp"

#include <mutex>
#include <string>

namespace gpgstack::transport::detail {

class ParticipantEvents {
 public:
  explicit ParticipantEvents(EventHandler handler) : handler_(std::move(handler)) {}
  /// Counts and reports one event of `kind` (PeerAuthorized, PeerUnauthorized or
  /// SecurityError) with `detail` (the peer, or the vendor's line).
  void report(EventKind kind, const std::string& detail);
  SecurityStatus status() const;

 private:
  EventHandler handler_;
  mutable std::mutex mutex_;
  SecurityStatus status_;
};

}  // namespace gpgstack::transport::detail
