#pragma once
// A vendor's ParticipantBackend: its core (the vendor participant, shared with
// every endpoint) and its typed writer and reader templates, instantiated per
// message kind at run time.
#include "kind_dispatch.hpp"

#include <memory>

namespace gpgstack::transport::detail {

template <class Core, template <class> class Writer, template <class> class Reader>
class VendorParticipant final : public ParticipantBackend {
 public:
  VendorParticipant(const ParticipantConfig& config, std::shared_ptr<ParticipantEvents> events)
      : core_(std::make_shared<Core>(config, std::move(events))) {}

  std::unique_ptr<WriterBackend> make_writer(MessageKind kind, const std::string& topic,
                                             const Qos& qos,
                                             std::shared_ptr<EndpointState> state) override {
    return make_writer_of_kind<Writer>(kind, core_, topic, qos, std::move(state));
  }
  std::unique_ptr<ReaderBackend> make_reader(MessageKind kind, const std::string& topic,
                                             const Qos& qos,
                                             std::shared_ptr<EndpointState> queue) override {
    return make_reader_of_kind<Reader>(kind, core_, topic, qos, std::move(queue));
  }

 private:
  std::shared_ptr<Core> core_;
};

}  // namespace gpgstack::transport::detail
