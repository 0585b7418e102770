#pragma once
#include "gpgstack/transport/participant.hpp"

#include <memory>

namespace gpgstack::transport::cyclonedds {

class CycloneCore;

/// The Cyclone DDS backend of Participant.
class CycloneParticipant final : public detail::ParticipantBackend {
 public:
  explicit CycloneParticipant(const ParticipantConfig& config);
  ~CycloneParticipant() override;

  std::unique_ptr<detail::WriterBackend> make_writer(MessageKind kind, const std::string& topic,
                                                     const Qos& qos,
                                                     std::shared_ptr<detail::EndpointState> state) override;
  std::unique_ptr<detail::ReaderBackend> make_reader(MessageKind kind, const std::string& topic,
                                                     const Qos& qos,
                                                     std::shared_ptr<detail::EndpointState> queue) override;

 private:
  std::shared_ptr<CycloneCore> core_;
};

}  // namespace gpgstack::transport::cyclonedds
