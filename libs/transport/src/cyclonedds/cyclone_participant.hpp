#pragma once
// The Cyclone DDS backend of Participant (its own translation unit, so that no other
// file includes the vendor's headers).
#include "gpgstack/transport/participant.hpp"

#include <memory>

namespace gpgstack::transport::cyclonedds {

/// Throws TransportError when Cyclone DDS refuses the participant.
std::unique_ptr<detail::ParticipantBackend> make_participant(
    const ParticipantConfig& config, std::shared_ptr<detail::ParticipantEvents> events);

}  // namespace gpgstack::transport::cyclonedds
