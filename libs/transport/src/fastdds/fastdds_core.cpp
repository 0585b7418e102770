#include "fastdds_core.hpp"

#include "fastdds_qos.hpp"
#include "gpgstack/transport/transport_error.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <algorithm>

namespace gpgstack::transport::fastdds {

namespace fd = eprosima::fastdds::dds;

FastDdsCore::FastDdsCore(const ParticipantConfig& config) {
  auto* factory = fd::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(static_cast<fd::DomainId_t>(config.domain_id),
                                             participant_qos(config.name, config.network));
  if (participant_ == nullptr)
    throw TransportError("Fast DDS could not create participant '" + config.name + "' on domain " +
                         std::to_string(config.domain_id));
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
