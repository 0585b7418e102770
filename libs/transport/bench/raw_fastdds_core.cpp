#include "raw_fastdds_core.hpp"

#include "fastdds/fastdds_qos.hpp"
#include "loopback_bind_guard.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <stdexcept>

namespace gpgstack::transport::bench {

namespace tf = gpgstack::transport::fastdds;

RawFastCore::RawFastCore(const Setup& s, fd::TypeSupport type) : type_(type) {
  gt::detail::enable_loopback_bind_guard();
  auto* factory = fd::DomainParticipantFactory::get_instance();
  participant_ =
      factory->create_participant(static_cast<fd::DomainId_t>(s.domain),
                                  tf::participant_qos(s.name, gt::NetworkConfig::loopback()));
  if (participant_ == nullptr) throw std::runtime_error("raw Fast DDS: no participant");
  publisher_ = participant_->create_publisher(fd::PublisherQos());
  subscriber_ = participant_->create_subscriber(fd::SubscriberQos());
  if (publisher_ == nullptr || subscriber_ == nullptr ||
      type_.register_type(participant_) != FastReturn::RETCODE_OK) {
    destroy();
    throw std::runtime_error("raw Fast DDS: no publisher/subscriber/type");
  }
  ping_ = participant_->create_topic(s.ping_topic, type_.get_type_name(), fd::TopicQos());
  pong_ = participant_->create_topic(s.pong_topic, type_.get_type_name(), fd::TopicQos());
  if (ping_ == nullptr || pong_ == nullptr) {
    destroy();
    throw std::runtime_error("raw Fast DDS: no topics");
  }
}

void RawFastCore::destroy() {
  participant_->delete_contained_entities();
  fd::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

}  // namespace gpgstack::transport::bench
