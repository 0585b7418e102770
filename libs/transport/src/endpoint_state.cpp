#include "gpgstack/transport/detail/endpoint_state.hpp"

#include "gpgstack/transport/log_rate.hpp"

#include <spdlog/spdlog.h>

namespace gpgstack::transport::detail {

EndpointState::EndpointState(std::string topic, EventHandler handler)
    : topic_(std::move(topic)), handler_(std::move(handler)) {}

void EndpointState::emit(EventKind kind, std::int32_t total, std::int32_t change,
                         std::string detail) {
  changed_.notify_all();
  if (handler_) handler_(Event{kind, topic_, total, change, std::move(detail)});
}

void EndpointState::matched(std::int32_t current, std::int32_t change) {
  {
    std::lock_guard lock(mutex_);
    status_.matched = current;
  }
  emit(EventKind::Matched, current, change, {});
}

void EndpointState::deadline_missed(bool offered, std::int32_t total, std::int32_t change) {
  {
    std::lock_guard lock(mutex_);
    status_.deadline_missed = total;
  }
  emit(offered ? EventKind::OfferedDeadlineMissed : EventKind::RequestedDeadlineMissed, total,
       change, {});
}

void EndpointState::incompatible_qos(bool offered, std::int32_t total, std::int32_t change,
                                     std::string policy) {
  {
    std::lock_guard lock(mutex_);
    status_.incompatible_qos = total;
    status_.last_incompatible_policy = policy;
  }
  spdlog::warn("transport: '{}': {} incompatible QoS with a peer, policy {} ({} so far)", topic_,
               offered ? "writer offers" : "reader requests", policy, total);
  emit(offered ? EventKind::OfferedIncompatibleQos : EventKind::RequestedIncompatibleQos, total,
       change, std::move(policy));
}

void EndpointState::liveliness_lost(std::int32_t total, std::int32_t change) {
  {
    std::lock_guard lock(mutex_);
    status_.liveliness_lost = total;
  }
  emit(EventKind::LivelinessLost, total, change, {});
}

void EndpointState::liveliness_changed(std::int32_t alive, std::int32_t change) {
  {
    std::lock_guard lock(mutex_);
    ++status_.liveliness_changes;
  }
  emit(EventKind::LivelinessChanged, alive, change, {});
}

void EndpointState::sample_lost(std::int32_t total, std::int32_t change) {
  {
    std::lock_guard lock(mutex_);
    status_.samples_lost = total;
  }
  emit(EventKind::SampleLost, total, change, {});
}

void EndpointState::reject(const std::string& reason) {
  std::int64_t count = 0;
  {
    std::lock_guard lock(mutex_);
    count = ++status_.rejected;
    status_.last_rejection = reason;
  }
  // A peer that sends garbage every cycle must not flood the log.
  if (worth_logging(static_cast<std::uint64_t>(count)))
    spdlog::warn("transport: '{}': rejected a received sample: {} ({} rejected so far)", topic_,
                 reason, count);
  emit(EventKind::MessageRejected, static_cast<std::int32_t>(count), 1, reason);
}

void EndpointState::foreign(std::int64_t key, const WriterGuid& writer, const WriterGuid& holder,
                            bool table_full) {
  std::int64_t count = 0;
  const std::string who = writer.to_string();
  {
    std::lock_guard lock(mutex_);
    count = ++status_.foreign;
    status_.last_foreign_writer = who;
  }
  std::string detail = "writer " + who + ", key " + std::to_string(key) + ": ";
  if (table_full)
    detail += "every key slot is held by a live writer";
  else if (holder.empty())
    detail += "not the writer this reader accepts";
  else
    detail += "the key is held by writer " + holder.to_string();
  if (worth_logging(static_cast<std::uint64_t>(count)))
    spdlog::warn("transport: '{}': refused a sample from a foreign writer: {} ({} refused so far)",
                 topic_, detail, count);
  emit(EventKind::ForeignWriter, static_cast<std::int32_t>(count), 1, std::move(detail));
}

EndpointStatus EndpointState::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

bool EndpointState::wait_for_matched(int count, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return status_.matched >= count; });
}

}  // namespace gpgstack::transport::detail
