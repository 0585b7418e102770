#include "cyclone_participant.hpp"

#include "../vendor_participant.hpp"
#include "cyclone_endpoints.hpp"

namespace gpgstack::transport::cyclonedds {

std::unique_ptr<detail::ParticipantBackend> make_participant(const ParticipantConfig& config) {
  return std::make_unique<detail::VendorParticipant<CycloneCore, CycloneWriter, CycloneReader>>(
      config);
}

}  // namespace gpgstack::transport::cyclonedds
