#include "gpgstack/transport/participant_config.hpp"

namespace gpgstack::transport {

std::string ParticipantConfig::check() const {
  if (domain_id < 0 || domain_id > 232)
    return "participant.domain_id = " + std::to_string(domain_id) + " must be in [0, 232]";
  if (name.empty()) return "participant.name is empty";
  if (security)
    if (std::string e = security->check(vendor); !e.empty()) return e;
  return network.check();
}

}  // namespace gpgstack::transport
