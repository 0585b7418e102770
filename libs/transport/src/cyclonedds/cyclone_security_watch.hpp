#pragma once
// Cyclone DDS 0.10 reports DDS Security failures (a peer's certificate from
// another CA, a handshake it cannot complete, permissions refused) only in its
// log, never through a status or listener. Its log sink (installed by the
// deserialization watch, which owns it) passes every line here; a line that is
// a security failure becomes a SecurityError event of every secure Cyclone
// participant of the process that watches.
#include "gpgstack/transport/detail/participant_events.hpp"

#include <dds/dds.h>

#include <memory>
#include <string_view>

namespace gpgstack::transport::cyclonedds {

void watch_security(const void* id, std::weak_ptr<detail::ParticipantEvents> events);
void unwatch_security(const void* id);
/// Whether a Cyclone log line of that priority reports a security failure.
bool is_security_failure(std::uint32_t priority, std::string_view line);
/// Called by the log sink for every line.
void report_security_line(std::uint32_t priority, std::string_view line);

}  // namespace gpgstack::transport::cyclonedds
