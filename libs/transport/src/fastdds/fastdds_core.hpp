#pragma once
// One Fast DDS domain participant with its publisher, subscriber and topics,
// shared by the participant object and every endpoint made from it (so that an
// endpoint can outlive the Participant handle).
#include "gpgstack/transport/participant.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace gpgstack::transport::fastdds {

class FastDdsCore {
 public:
  /// Creates the participant with the loopback (or configured) transport built in
  /// code. Throws TransportError.
  FastDdsCore(const ParticipantConfig& config, std::shared_ptr<detail::ParticipantEvents> events);
  ~FastDdsCore();
  FastDdsCore(const FastDdsCore&) = delete;
  FastDdsCore& operator=(const FastDdsCore&) = delete;

  /// The topic of that name, created (and its type registered) on first use.
  /// Throws TransportError when the name is taken by another type.
  eprosima::fastdds::dds::Topic* topic(const std::string& name,
                                       eprosima::fastdds::dds::TypeSupport type);

  /// A reader on `topic` whose history holds payloads up to `type_size` (+ 3)
  /// bytes: the registered type's m_typeSize is `type_size` while the reader is
  /// created (Fast DDS reads it only then), its own value otherwise.
  eprosima::fastdds::dds::DataReader* create_reader(
      eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataReaderQos& qos,
      eprosima::fastdds::dds::DataReaderListener* listener, std::uint32_t type_size);

  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  /// Authentication results (DDS Security) into the participant's events.
  class Listener final : public eprosima::fastdds::dds::DomainParticipantListener {
   public:
    explicit Listener(std::shared_ptr<detail::ParticipantEvents> events)
        : events_(std::move(events)) {}
    void onParticipantAuthentication(
        eprosima::fastdds::dds::DomainParticipant* participant,
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

   private:
    std::shared_ptr<detail::ParticipantEvents> events_;
  };
  Listener listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace gpgstack::transport::fastdds
