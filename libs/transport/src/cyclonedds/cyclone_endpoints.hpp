#pragma once
// Typed Cyclone DDS writer and reader of one domain message type T. Listener
// callbacks run on Cyclone's threads; dds_delete waits for running ones, so the
// destructors delete the entity before anything the callbacks use.
#include "cyclone_conversions.hpp"
#include "cyclone_core.hpp"
#include "cyclone_deserialization_watch.hpp"
#include "cyclone_qos.hpp"
#include "gpgstack/transport/detail/reader_queue.hpp"
#include "gpgstack/transport/transport_error.hpp"

#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace gpgstack::transport::cyclonedds {

struct ListenerDeleter {
  void operator()(dds_listener_t* l) const { dds_delete_listener(l); }
};
using ListenerPtr = std::unique_ptr<dds_listener_t, ListenerDeleter>;

template <class T>
class CycloneWriter final : public detail::WriterBackend {
 public:
  using Binding = CycloneBinding<T>;

  CycloneWriter(std::shared_ptr<CycloneCore> core, const std::string& topic, const Qos& qos,
                std::shared_ptr<detail::EndpointState> state)
      : core_(std::move(core)), state_(std::move(state)) {
    const dds_entity_t t = core_->topic(topic, Binding::descriptor());
    ListenerPtr listener(dds_create_listener(this));
    dds_lset_publication_matched(listener.get(), &CycloneWriter::on_matched);
    dds_lset_offered_deadline_missed(listener.get(), &CycloneWriter::on_deadline);
    dds_lset_offered_incompatible_qos(listener.get(), &CycloneWriter::on_incompatible);
    dds_lset_liveliness_lost(listener.get(), &CycloneWriter::on_liveliness_lost);
    writer_ = dds_create_writer(core_->participant(), t, endpoint_qos(qos).get(), listener.get());
    if (writer_ < 0)
      throw TransportError("Cyclone DDS could not create a writer on '" + topic +
                           "': " + cyclone_error(writer_));
  }
  ~CycloneWriter() override { dds_delete(writer_); }

  std::string write(const void* message) override {
    std::lock_guard lock(mutex_);
    const auto& sample = outbound_.fill(*static_cast<const T*>(message));
    if (const dds_return_t rc = dds_write(writer_, &sample); rc < 0)
      return "Cyclone DDS failed to write on '" + state_->topic() + "': " + cyclone_error(rc);
    return {};
  }
  WriterGuid guid() const override {
    dds_guid_t g;
    WriterGuid out;
    if (dds_get_guid(writer_, &g) == DDS_RETCODE_OK)
      std::copy(std::begin(g.v), std::end(g.v), out.bytes.begin());
    return out;
  }

 private:
  static CycloneWriter& self(void* arg) { return *static_cast<CycloneWriter*>(arg); }
  static void on_matched(dds_entity_t, const dds_publication_matched_status_t s, void* arg) {
    self(arg).state_->matched(static_cast<std::int32_t>(s.current_count), s.current_count_change);
  }
  static void on_deadline(dds_entity_t, const dds_offered_deadline_missed_status_t s, void* arg) {
    self(arg).state_->deadline_missed(true, static_cast<std::int32_t>(s.total_count),
                                      s.total_count_change);
  }
  static void on_incompatible(dds_entity_t, const dds_offered_incompatible_qos_status_t s,
                              void* arg) {
    self(arg).state_->incompatible_qos(
        true, static_cast<std::int32_t>(s.total_count), s.total_count_change,
        policy_name(static_cast<dds_qos_policy_id_t>(s.last_policy_id)));
  }
  static void on_liveliness_lost(dds_entity_t, const dds_liveliness_lost_status_t s, void* arg) {
    self(arg).state_->liveliness_lost(static_cast<std::int32_t>(s.total_count),
                                      s.total_count_change);
  }

  std::shared_ptr<CycloneCore> core_;
  std::shared_ptr<detail::EndpointState> state_;
  dds_entity_t writer_ = 0;
  std::mutex mutex_;
  CycloneOutbound<T> outbound_;
};

template <class T>
class CycloneReader final : public detail::ReaderBackend {
 public:
  using Binding = CycloneBinding<T>;

  CycloneReader(std::shared_ptr<CycloneCore> core, const std::string& topic, const Qos& qos,
                std::shared_ptr<detail::ReaderQueue<T>> queue)
      : core_(std::move(core)), queue_(std::move(queue)) {
    const dds_entity_t t = core_->topic(topic, Binding::descriptor());
    ListenerPtr listener(dds_create_listener(this));
    dds_lset_data_available(listener.get(), &CycloneReader::on_data);
    dds_lset_subscription_matched(listener.get(), &CycloneReader::on_matched);
    dds_lset_requested_deadline_missed(listener.get(), &CycloneReader::on_deadline);
    dds_lset_requested_incompatible_qos(listener.get(), &CycloneReader::on_incompatible);
    dds_lset_liveliness_changed(listener.get(), &CycloneReader::on_liveliness);
    dds_lset_sample_lost(listener.get(), &CycloneReader::on_lost);
    reader_ = dds_create_reader(core_->participant(), t, endpoint_qos(qos).get(), listener.get());
    if (reader_ < 0)
      throw TransportError("Cyclone DDS could not create a reader on '" + topic +
                           "': " + cyclone_error(reader_));
    // Samples Cyclone itself fails to deserialize never reach drain(): count them too.
    watch_undeserializable(this, topic, Binding::descriptor()->m_typename,
                           Binding::deserialize_checks, queue_);
    drain();  // transient-local samples may have arrived before the listener ran
  }
  ~CycloneReader() override {
    unwatch_undeserializable(this);
    dds_delete(reader_);
  }

 private:
  static constexpr int kBatch = 16;
  static constexpr std::size_t kMaxCachedWriters = 64;
  static CycloneReader& self(void* arg) { return *static_cast<CycloneReader*>(arg); }

  void drain() {
    std::lock_guard lock(drain_mutex_);
    for (;;) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(reader_, samples, infos, kBatch, kBatch);
      if (n <= 0) return;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        T message;
        const auto& sample = *static_cast<const typename Binding::Sample*>(samples[i]);
        if (std::string reason = from_cyclone(sample, message); !reason.empty())
          queue_->reject(reason);
        else
          queue_->offer(std::move(message), writer_of(infos[i].publication_handle));
      }
      dds_return_loan(reader_, samples, n);
      if (n < kBatch) return;
    }
  }

  // The GUID of a matched writer from the reader-local handle Cyclone gives each
  // sample, looked up once per writer (dds_get_matched_publication_data allocates).
  // Bounded: writers come and go over a long run; the cache starts over when full.
  WriterGuid writer_of(dds_instance_handle_t handle) {
    for (const auto& [h, guid] : writers_)
      if (h == handle) return guid;
    WriterGuid guid;
    if (dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader_, handle)) {
      std::copy(std::begin(e->key.v), std::end(e->key.v), guid.bytes.begin());
      dds_builtintopic_free_endpoint(e);
    }
    if (writers_.size() >= kMaxCachedWriters) writers_.clear();
    writers_.emplace_back(handle, guid);
    return guid;
  }

  static void on_data(dds_entity_t, void* arg) { self(arg).drain(); }
  static void on_matched(dds_entity_t, const dds_subscription_matched_status_t s, void* arg) {
    self(arg).queue_->matched(static_cast<std::int32_t>(s.current_count), s.current_count_change);
  }
  static void on_deadline(dds_entity_t, const dds_requested_deadline_missed_status_t s, void* arg) {
    self(arg).queue_->deadline_missed(false, static_cast<std::int32_t>(s.total_count),
                                      s.total_count_change);
  }
  static void on_incompatible(dds_entity_t, const dds_requested_incompatible_qos_status_t s,
                              void* arg) {
    self(arg).queue_->incompatible_qos(
        false, static_cast<std::int32_t>(s.total_count), s.total_count_change,
        policy_name(static_cast<dds_qos_policy_id_t>(s.last_policy_id)));
  }
  static void on_liveliness(dds_entity_t, const dds_liveliness_changed_status_t s, void* arg) {
    self(arg).queue_->liveliness_changed(static_cast<std::int32_t>(s.alive_count),
                                         s.alive_count_change);
  }
  static void on_lost(dds_entity_t, const dds_sample_lost_status_t s, void* arg) {
    self(arg).queue_->sample_lost(static_cast<std::int32_t>(s.total_count), s.total_count_change);
  }

  std::shared_ptr<CycloneCore> core_;
  std::shared_ptr<detail::ReaderQueue<T>> queue_;
  dds_entity_t reader_ = 0;
  std::mutex drain_mutex_;  // also guards writers_ (writer_of runs inside drain)
  std::vector<std::pair<dds_instance_handle_t, WriterGuid>> writers_;
};

}  // namespace gpgstack::transport::cyclonedds
