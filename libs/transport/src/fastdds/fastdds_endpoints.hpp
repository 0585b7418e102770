#pragma once
// Typed Fast DDS writer and reader of one domain message type T: they convert at
// the edge and report the vendor's status callbacks into the endpoint state.
#include "fastdds_bounded_type.hpp"
#include "fastdds_conversions.hpp"
#include "fastdds_core.hpp"
#include "fastdds_qos.hpp"
#include "gpgstack/transport/detail/reader_queue.hpp"
#include "gpgstack/transport/transport_error.hpp"

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <memory>
#include <mutex>

namespace gpgstack::transport::fastdds {

inline WriterGuid to_writer_guid(const eprosima::fastrtps::rtps::GUID_t& g) {
  WriterGuid out;
  std::copy(std::begin(g.guidPrefix.value), std::end(g.guidPrefix.value), out.bytes.begin());
  std::copy(std::begin(g.entityId.value), std::end(g.entityId.value), out.bytes.begin() + 12);
  return out;
}

template <class T>
class FastWriter final : public detail::WriterBackend,
                         private eprosima::fastdds::dds::DataWriterListener {
 public:
  using Binding = FastBinding<T>;

  FastWriter(std::shared_ptr<FastDdsCore> core, const std::string& topic, const Qos& qos,
             std::shared_ptr<detail::EndpointState> state)
      : core_(std::move(core)), state_(std::move(state)) {
    auto* t = core_->topic(topic, eprosima::fastdds::dds::TypeSupport(new BoundedPubSubType<T>()));
    writer_ = core_->publisher()->create_datawriter(t, writer_qos(qos), this,
                                                    eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr)
      throw TransportError("Fast DDS could not create a writer on '" + topic + "'");
  }
  ~FastWriter() override {
    writer_->set_listener(nullptr);
    core_->publisher()->delete_datawriter(writer_);
  }

  std::string write(const void* message) override {
    std::lock_guard lock(mutex_);
    to_fast(*static_cast<const T*>(message), sample_);
    if (!writer_->write(&sample_)) return "Fast DDS failed to write on '" + state_->topic() + "'";
    return {};
  }
  WriterGuid guid() const override { return to_writer_guid(writer_->guid()); }

 private:
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    state_->matched(s.current_count, s.current_count_change);
  }
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override {
    state_->deadline_missed(true, s.total_count, s.total_count_change);
  }
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override {
    state_->incompatible_qos(true, s.total_count, s.total_count_change,
                             policy_name(s.last_policy_id));
  }
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override {
    state_->liveliness_lost(s.total_count, s.total_count_change);
  }

  std::shared_ptr<FastDdsCore> core_;
  std::shared_ptr<detail::EndpointState> state_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::mutex mutex_;
  typename Binding::Sample sample_;  // reused: its sequences keep their capacity
};

template <class T>
class FastReader final : public detail::ReaderBackend,
                         private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Binding = FastBinding<T>;

  FastReader(std::shared_ptr<FastDdsCore> core, const std::string& topic, const Qos& qos,
             std::shared_ptr<detail::ReaderQueue<T>> queue)
      : core_(std::move(core)), queue_(std::move(queue)) {
    auto* t = core_->topic(topic, eprosima::fastdds::dds::TypeSupport(new BoundedPubSubType<T>()));
    // Payloads above the type's maximum are refused by Fast DDS before allocating
    // (reader_qos: preallocated history); its log line about it names only this
    // reader's history size, which watch_oversize makes unique.
    const std::uint32_t type_size = watch_oversize(
        this, t->get_type_name(), BoundedPubSubType<T>().max_serialized_size(), queue_);
    reader_ = core_->create_reader(t, reader_qos(qos), this, type_size);
    if (reader_ == nullptr) {
      unwatch_oversize(this);
      throw TransportError("Fast DDS could not create a reader on '" + topic + "'");
    }
  }
  ~FastReader() override {
    unwatch_oversize(this);
    reader_->set_listener(nullptr);
    core_->subscriber()->delete_datareader(reader_);
  }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    // Samples that fail to deserialize (BoundedPubSubType) are dropped inside
    // take_next_sample, which goes on to the next one: collect why, in order.
    TakeRejections failed;
    const auto report_failed = [&] {
      for (const std::string& reason : failed.take()) queue_->reject(reason);
    };
    for (;;) {
      const bool took = reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK;
      report_failed();
      if (!took) break;
      if (!info.valid_data) continue;  // disposal / unregistration notices
      T message;
      if (std::string reason = from_fast(sample_, message); !reason.empty()) {
        queue_->reject(reason);
        continue;
      }
      queue_->offer(std::move(message), to_writer_guid(info.sample_identity.writer_guid()));
    }
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    queue_->matched(s.current_count, s.current_count_change);
  }
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override {
    queue_->deadline_missed(false, s.total_count, s.total_count_change);
  }
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override {
    queue_->incompatible_qos(false, s.total_count, s.total_count_change,
                             policy_name(s.last_policy_id));
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    queue_->liveliness_changed(s.alive_count, s.alive_count_change);
  }
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& s) override {
    queue_->sample_lost(s.total_count, s.total_count_change);
  }

  std::shared_ptr<FastDdsCore> core_;
  std::shared_ptr<detail::ReaderQueue<T>> queue_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  typename Binding::Sample sample_;  // only the listener thread touches it
};

}  // namespace gpgstack::transport::fastdds
