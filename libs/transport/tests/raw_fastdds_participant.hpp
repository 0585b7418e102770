#pragma once
// A Fast DDS participant made with the vendor API directly, with the transport's
// loopback-only DomainParticipantQos (the vendor default multicasts on every
// interface): the writers of what a broken or hostile peer sends, past gpgstack's
// own validation. For the edge tests and the hostile peer of the bad-input test.
#include "raw_fastdds_cdr_type.hpp"

#include "fastdds/fastdds_qos.hpp"  // private: loopback participant, endpoint QoS

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <string>

namespace gpgstack::transport::testing {

class RawFast {
 public:
  explicit RawFast(const std::string& name = "raw-fastdds") {
    namespace fd = eprosima::fastdds::dds;
    participant_ = fd::DomainParticipantFactory::get_instance()->create_participant(
        0, fastdds::participant_qos(name, NetworkConfig::loopback()));
    if (participant_ != nullptr) publisher_ = participant_->create_publisher(fd::PublisherQos());
  }
  ~RawFast() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
  }
  RawFast(const RawFast&) = delete;
  RawFast& operator=(const RawFast&) = delete;

  bool ok() const { return participant_ != nullptr && publisher_ != nullptr; }

  /// A writer with `qos` (ours: fastdds::writer_qos of a transport Qos, set
  /// explicitly, since Fast DDS writers default to transient-local); nullptr if
  /// the vendor refuses it.
  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::TypeSupport type,
                                             const std::string& topic,
                                             const eprosima::fastdds::dds::DataWriterQos& qos) {
    namespace fd = eprosima::fastdds::dds;
    if (participant_->find_type(type.get_type_name()).empty() &&
        type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      return nullptr;
    fd::Topic* t = participant_->create_topic(topic, type.get_type_name(), fd::TopicQos());
    if (t == nullptr) return nullptr;
    return publisher_->create_datawriter(t, qos);
  }

  /// A writer of CDR bytes (RawCdrType) of the IDL type `type_name`. Its history
  /// allocates each sample at its size (the default would preallocate 100
  /// payloads of the 4 MB maximum).
  eprosima::fastdds::dds::DataWriter* cdr_writer(const std::string& type_name,
                                                 const std::string& topic, const Qos& qos) {
    eprosima::fastdds::dds::DataWriterQos q = fastdds::writer_qos(qos);
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
    return writer(eprosima::fastdds::dds::TypeSupport(new RawCdrType(type_name, 4u << 20)), topic,
                  q);
  }

  static int matched(eprosima::fastdds::dds::DataWriter* writer) {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    if (writer->get_publication_matched_status(s) != ReturnCode_t::RETCODE_OK) return -1;
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
};

}  // namespace gpgstack::transport::testing
