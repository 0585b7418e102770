#pragma once
#include "gpgstack/transport/participant.hpp"

#include <memory>

namespace gpgstack::transport::fastdds {

class FastDdsCore;

/// The Fast DDS backend of Participant.
class FastDdsParticipant final : public detail::ParticipantBackend {
 public:
  explicit FastDdsParticipant(const ParticipantConfig& config);
  ~FastDdsParticipant() override;

  std::unique_ptr<detail::WriterBackend> make_writer(MessageKind kind, const std::string& topic,
                                                     const Qos& qos,
                                                     std::shared_ptr<detail::EndpointState> state) override;
  std::unique_ptr<detail::ReaderBackend> make_reader(MessageKind kind, const std::string& topic,
                                                     const Qos& qos,
                                                     std::shared_ptr<detail::EndpointState> queue) override;

 private:
  std::shared_ptr<FastDdsCore> core_;
};

}  // namespace gpgstack::transport::fastdds
