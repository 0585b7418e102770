#include "fastdds_participant.hpp"

#include "../vendor_participant.hpp"
#include "fastdds_endpoints.hpp"

namespace gpgstack::transport::fastdds {

std::unique_ptr<detail::ParticipantBackend> make_participant(const ParticipantConfig& config) {
  return std::make_unique<detail::VendorParticipant<FastDdsCore, FastWriter, FastReader>>(config);
}

}  // namespace gpgstack::transport::fastdds
