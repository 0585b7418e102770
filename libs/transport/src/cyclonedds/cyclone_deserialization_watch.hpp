#pragma once
#include "gpgstack/transport/detail/endpoint_state.hpp"

#include <memory>
#include <string>

namespace gpgstack::transport::cyclonedds {

/// Cyclone DDS checks what it deserializes (enum values in range, sequences and
/// strings within their IDL bounds, a well-formed CDR stream) and drops a sample
/// that fails before any reader sees it: no status, no listener, only a warning
/// "deserialization <topic>/<type> failed (<why>)" in its log. It likewise drops a
/// sample above the domain's MaxSampleSize when its first fragment arrives, with a
/// warning "dropping oversize (<size> > <max>) sample … <topic>/<type>". Such a sample
/// would vanish uncounted on Cyclone (Fast DDS does not check enums: from_fast
/// rejects them). So the first watch installs a Cyclone log sink that forwards
/// every Cyclone log line to spdlog and turns both warnings into rejections
/// (EndpointState::reject) of the watching readers of that topic and type.
/// `checks` names what Cyclone checks in that type besides the CDR stream.
/// Installs the process's Cyclone log sink (once): every Cyclone log line goes to
/// spdlog, to this watch and to the security watch (cyclone_security_watch.hpp).
void install_log_sink();
void watch_undeserializable(const void* id, const std::string& topic, const std::string& type_name,
                            std::string checks, std::weak_ptr<detail::EndpointState> reader);
void unwatch_undeserializable(const void* id);

}  // namespace gpgstack::transport::cyclonedds
