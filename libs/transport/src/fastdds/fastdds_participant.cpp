#include "fastdds_participant.hpp"

#include "../kind_dispatch.hpp"
#include "fastdds_endpoints.hpp"

namespace gpgstack::transport::fastdds {

FastDdsParticipant::FastDdsParticipant(const ParticipantConfig& config) : core_(std::make_shared<FastDdsCore>(config)) {}

FastDdsParticipant::~FastDdsParticipant() = default;

std::unique_ptr<detail::WriterBackend> FastDdsParticipant::make_writer(
    MessageKind kind, const std::string& topic, const Qos& qos,
    std::shared_ptr<detail::EndpointState> state) {
  return detail::make_writer_of_kind<FastWriter>(kind, core_, topic, qos, std::move(state));
}

std::unique_ptr<detail::ReaderBackend> FastDdsParticipant::make_reader(
    MessageKind kind, const std::string& topic, const Qos& qos,
    std::shared_ptr<detail::EndpointState> queue) {
  return detail::make_reader_of_kind<FastReader>(kind, core_, topic, qos, std::move(queue));
}

}  // namespace gpgstack::transport::fastdds
