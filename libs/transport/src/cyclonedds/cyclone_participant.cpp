#include "cyclone_participant.hpp"

#include "../vendor_participant.hpp"
#include "cyclone_endpoints.hpp"

namespace gpgstack::transport::cyclonedds {

std::unique_ptr<detail::ParticipantBackend> make_participant(
    const ParticipantConfig& config, std::shared_ptr<detail::ParticipantEvents> events) {
  return std::make_unique<detail::VendorParticipant<CycloneCore, CycloneWriter, CycloneReader>>(
      config, std::move(events));
}

}  // namespace gpgstack::transport::cyclonedds
