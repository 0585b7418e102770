#pragma once
// A reader's delivery side: the vendor backend offers each converted sample with
// its writer's GUID; it is validated, its writer checked against the reader's
// WriterTrust, then handed to the message handler or queued (keep-last: the
// oldest is dropped when full) for take().
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/transport/detail/endpoint_state.hpp"
#include "gpgstack/transport/detail/writer_pin.hpp"

#include <deque>
#include <functional>
#include <optional>

namespace gpgstack::transport::detail {

template <class T>
class ReaderQueue final : public EndpointState {
 public:
  using MessageHandler = std::function<void(const T&)>;

  ReaderQueue(std::string topic, EventHandler on_event, MessageHandler on_message,
              std::size_t depth, WriterTrust trust)
      : EndpointState(std::move(topic), std::move(on_event)),
        on_message_(std::move(on_message)),
        depth_(depth),
        pin_(trust) {}

  /// Called by the backend's listener with a converted sample and its writer.
  void offer(T&& message, const WriterGuid& writer) {
    if (std::string reason = messages::validate(message); !reason.empty()) {
      reject(reason);
      return;
    }
    const std::int64_t key = source_key(message);
    WriterPin::Verdict verdict;
    {
      std::lock_guard lock(mutex_);
      verdict = pin_.admit(key, writer, WriterPin::Clock::now());
    }
    if (!verdict.accepted) {
      foreign(key, writer, verdict.holder, verdict.table_full);
      return;
    }
    if (on_message_) {
      on_message_(message);
      std::lock_guard lock(mutex_);
      ++status_.received;
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= depth_) {
        queue_.pop_front();
        ++status_.overflowed;
      }
      queue_.push_back(std::move(message));
    }
    changed_.notify_all();
  }

  std::optional<T> take() {
    std::lock_guard lock(mutex_);
    return pop_locked();
  }

  std::optional<T> take(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return !queue_.empty(); });
    return pop_locked();
  }

 private:
  std::optional<T> pop_locked() {
    if (queue_.empty()) return std::nullopt;
    std::optional<T> out(std::move(queue_.front()));
    queue_.pop_front();
    ++status_.received;
    return out;
  }

  MessageHandler on_message_;
  std::size_t depth_;
  WriterPin pin_;  // under mutex_
  std::deque<T> queue_;
};

}  // namespace gpgstack::transport::detail
