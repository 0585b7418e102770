#include "fastdds_core.hpp"

#include "fastdds_qos.hpp"
#include "gpgstack/transport/transport_error.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <algorithm>
#include <sstream>

namespace gpgstack::transport::fastdds {

namespace fd = eprosima::fastdds::dds;

void FastDdsCore::Listener::onParticipantAuthentication(
    fd::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  std::ostringstream guid;
  guid << info.guid;
  const bool ok = info.status ==
                  eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT;
  events_->report(ok ? EventKind::PeerAuthorized : EventKind::PeerUnauthorized, guid.str());
}

FastDdsCore::FastDdsCore(const ParticipantConfig& config,
                         std::shared_ptr<detail::ParticipantEvents> events)
    : listener_(std::move(events)) {
  auto* factory = fd::DomainParticipantFactory::get_instance();
  fd::DomainParticipantQos qos = participant_qos(config.name, config.network);
  const bool secure = config.security && config.security->authenticated();
  if (secure) add_security(*config.security, qos);
  // The listener takes no status (each endpoint has its own); authentication
  // results reach it whatever the mask.
  participant_ = factory->create_participant(static_cast<fd::DomainId_t>(config.domain_id), qos,
                                             &listener_, fd::StatusMask::none());
  if (participant_ == nullptr)
    throw TransportError(
        "Fast DDS could not create participant '" + config.name + "' on domain " +
        std::to_string(config.domain_id) +
        (secure ? " with DDS Security as '" + config.security->identity +
                      "': Fast DDS refused the identity, its permissions or the governance "
                      "(an expired or foreign certificate, a document not signed by the fleet "
                      "CA, or no grant for this domain; Fast DDS logs why at Warning level only)"
                : ""));
  publisher_ = participant_->create_publisher(fd::PublisherQos());
  subscriber_ = participant_->create_subscriber(fd::SubscriberQos());
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw TransportError("Fast DDS could not create the publisher/subscriber of '" + config.name +
                         "'");
  }
}

FastDdsCore::~FastDdsCore() {
  // Every endpoint holds a reference to this core, so none is left when this runs.
  participant_->delete_contained_entities();
  fd::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fd::Topic* FastDdsCore::topic(const std::string& name, fd::TypeSupport type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second->get_type_name() != type.get_type_name())
      throw TransportError("topic '" + name + "' already has type " + it->second->get_type_name() +
                           ", not " + type.get_type_name());
    return it->second;
  }
  if (participant_->find_type(type.get_type_name()).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw TransportError("Fast DDS could not register type " + type.get_type_name());
  fd::Topic* t = participant_->create_topic(name, type.get_type_name(), fd::TopicQos());
  if (t == nullptr) throw TransportError("Fast DDS could not create topic '" + name + "'");
  topics_.emplace(name, t);
  return t;
}

fd::DataReader* FastDdsCore::create_reader(fd::Topic* topic, const fd::DataReaderQos& qos,
                                           fd::DataReaderListener* listener,
                                           std::uint32_t type_size) {
  std::lock_guard lock(mutex_);  // also held by topic(), which may register types
  fd::TypeSupport type = participant_->find_type(topic->get_type_name());
  if (type.empty()) return nullptr;
  const std::uint32_t own = type->m_typeSize;
  type->m_typeSize = std::max(own, type_size);
  fd::DataReader* reader =
      subscriber_->create_datareader(topic, qos, listener, fd::StatusMask::all());
  type->m_typeSize = own;
  return reader;
}

}  // namespace gpgstack::transport::fastdds
