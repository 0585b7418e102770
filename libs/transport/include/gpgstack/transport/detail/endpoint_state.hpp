#pragma once
// The part of an endpoint that both the caller's thread and the vendor's listener
// threads touch: counters, the matched count (with a wait on it) and the event
// handler. Vendor backends report into it; Publisher/Subscriber read from it.
#include "gpgstack/transport/events.hpp"
#include "gpgstack/transport/writer_guid.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>

namespace gpgstack::transport::detail {

class EndpointState {
 public:
  EndpointState(std::string topic, EventHandler handler);
  virtual ~EndpointState() = default;

  const std::string& topic() const { return topic_; }

  // --- reported by backends (any thread) ---
  void matched(std::int32_t current, std::int32_t change);
  void deadline_missed(bool offered, std::int32_t total, std::int32_t change);
  void incompatible_qos(bool offered, std::int32_t total, std::int32_t change, std::string policy);
  void liveliness_lost(std::int32_t total, std::int32_t change);
  void liveliness_changed(std::int32_t alive, std::int32_t change);
  void sample_lost(std::int32_t total, std::int32_t change);
  void written() {
    std::lock_guard lock(mutex_);
    ++status_.written;
  }
  void refused() {
    std::lock_guard lock(mutex_);
    ++status_.refused;
  }

  /// A sample that failed conversion or validation: counted, logged (the first
  /// ones and then every 100th), reported as MessageRejected.
  void reject(const std::string& reason);
  /// A valid sample of `key` from `writer`, which the reader's WriterTrust does
  /// not accept (`holder`: the writer it accepts, empty when none or when the
  /// table of keys is full): counted, logged at the same rate with both GUIDs,
  /// reported as ForeignWriter.
  void foreign(std::int64_t key, const WriterGuid& writer, const WriterGuid& holder,
               bool table_full);

  // --- read by the caller ---
  EndpointStatus status() const;
  /// Waits until at least `count` peers are matched; false on timeout.
  bool wait_for_matched(int count, std::chrono::milliseconds timeout);

 protected:
  void emit(EventKind kind, std::int32_t total, std::int32_t change, std::string detail);
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  EndpointStatus status_;

 private:
  std::string topic_;
  EventHandler handler_;
};

}  // namespace gpgstack::transport::detail
