#include "fastdds_participant.hpp"

#include "../vendor_participant.hpp"
#include "fastdds_endpoints.hpp"

namespace gpgstack::transport::fastdds {

std::unique_ptr<detail::ParticipantBackend> make_participant(
    const ParticipantConfig& config, std::shared_ptr<detail::ParticipantEvents> events) {
  return std::make_unique<detail::VendorParticipant<FastDdsCore, FastWriter, FastReader>>(
      config, std::move(events));
}

}  // namespace gpgstack::transport::fastdds
