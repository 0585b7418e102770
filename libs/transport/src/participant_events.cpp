#include "gpgstack/transport/detail/participant_events.hpp"

namespace gpgstack::transport::detail {

void ParticipantEvents::report(EventKind kind, const std::string& detail) {
  Event e;
  e.kind = kind;
  e.detail = detail;
  {
    std::lock_guard lock(mutex_);
    std::int32_t* count = nullptr;
    switch (kind) {
      case EventKind::PeerAuthorized: count = &status_.authorized; break;
      case EventKind::PeerUnauthorized:
        count = &status_.unauthorized;
        status_.last_unauthorized = detail;
        break;
      case EventKind::SecurityError:
        count = &status_.errors;
        status_.last_error = detail;
        break;
      default: return;  // endpoint events are counted by their endpoints
    }
    e.total_count = ++*count;
    e.change = 1;
  }
  if (handler_) handler_(e);
}

SecurityStatus ParticipantEvents::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace gpgstack::transport::detail
