#pragma once
// A typed reader. Samples that fail conversion or validation are dropped at the
// edge (counted in status().rejected, logged, reported as MessageRejected). Valid
// ones go to the message handler when one was given (on a DDS thread), else into
// a keep-last queue read with take().
#include "gpgstack/transport/detail/backend.hpp"
#include "gpgstack/transport/detail/reader_queue.hpp"

#include <chrono>
#include <memory>
#include <optional>

namespace gpgstack::transport {

template <class T>
class Subscriber {
 public:
  Subscriber(std::shared_ptr<detail::ReaderQueue<T>> queue,
             std::unique_ptr<detail::ReaderBackend> backend)
      : queue_(std::move(queue)), backend_(std::move(backend)) {}

  /// The oldest queued message, if any.
  std::optional<T> take() { return queue_->take(); }
  /// Waits up to `timeout` for a message.
  std::optional<T> take(std::chrono::milliseconds timeout) { return queue_->take(timeout); }

  bool wait_for_matched(int count, std::chrono::milliseconds timeout) {
    return queue_->wait_for_matched(count, timeout);
  }
  EndpointStatus status() const { return queue_->status(); }
  const std::string& topic() const { return queue_->topic(); }

 private:
  std::shared_ptr<detail::ReaderQueue<T>> queue_;
  std::unique_ptr<detail::ReaderBackend> backend_;  // destroyed first: no more offers
};

}  // namespace gpgstack::transport
