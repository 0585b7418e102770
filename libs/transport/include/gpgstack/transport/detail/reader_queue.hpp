#pragma once
// A reader's delivery side: the vendor backend offers each converted sample; it is
// validated, then handed to the message handler or queued (keep-last: the oldest
// is dropped when full) for take().
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/transport/detail/endpoint_state.hpp"

#include <deque>
#include <functional>
#include <optional>

namespace gpgstack::transport::detail {

template <class T>
class ReaderQueue final : public EndpointState {
 public:
  using MessageHandler = std::function<void(const T&)>;

  ReaderQueue(std::string topic, EventHandler on_event, MessageHandler on_message,
              std::size_t depth)
      : EndpointState(std::move(topic), std::move(on_event)),
        on_message_(std::move(on_message)),
        depth_(depth) {}

  /// Called by the backend's listener with a converted sample.
  void offer(T&& message) {
    if (std::string reason = messages::validate(message); !reason.empty()) {
      reject(reason);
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
  std::deque<T> queue_;
};

}  // namespace gpgstack::transport::detail
