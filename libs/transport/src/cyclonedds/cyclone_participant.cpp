#include "cyclone_participant.hpp"

#include "../kind_dispatch.hpp"
#include "cyclone_endpoints.hpp"

namespace gpgstack::transport::cyclonedds {

CycloneParticipant::CycloneParticipant(const ParticipantConfig& config) : core_(std::make_shared<CycloneCore>(config)) {}

CycloneParticipant::~CycloneParticipant() = default;

std::unique_ptr<detail::WriterBackend> CycloneParticipant::make_writer(
    MessageKind kind, const std::string& topic, const Qos& qos,
    std::shared_ptr<detail::EndpointState> state) {
  return detail::make_writer_of_kind<CycloneWriter>(kind, core_, topic, qos, std::move(state));
}

std::unique_ptr<detail::ReaderBackend> CycloneParticipant::make_reader(
    MessageKind kind, const std::string& topic, const Qos& qos,
    std::shared_ptr<detail::EndpointState> queue) {
  return detail::make_reader_of_kind<CycloneReader>(kind, core_, topic, qos, std::move(queue));
}

}  // namespace gpgstack::transport::cyclonedds
