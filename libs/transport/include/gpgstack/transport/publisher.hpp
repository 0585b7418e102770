#pragma once
// A typed writer. Every message is validated before it is written: a bad one is
// refused (counted) and never reaches DDS.
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/transport/detail/backend.hpp"

#include <chrono>
#include <memory>
#include <string>

namespace gpgstack::transport {

struct WriteResult {
  bool ok = true;
  std::string error;  ///< why the message was refused or the write failed
  explicit operator bool() const { return ok; }
};

template <class T>
class Publisher {
 public:
  Publisher(std::shared_ptr<detail::EndpointState> state,
            std::unique_ptr<detail::WriterBackend> backend)
      : state_(std::move(state)), backend_(std::move(backend)) {}

  [[nodiscard]] WriteResult write(const T& message) {
    if (std::string reason = messages::validate(message); !reason.empty()) {
      state_->refused();
      return {false, "refused a message for '" + state_->topic() + "': " + reason};
    }
    if (std::string error = backend_->write(&message); !error.empty()) {
      state_->refused();
      return {false, std::move(error)};
    }
    state_->written();
    return {};
  }

  /// Waits until at least `count` readers are matched; false on timeout. Write the
  /// first sample of a volatile topic only after this: discovery over unicast can
  /// take seconds.
  bool wait_for_matched(int count, std::chrono::milliseconds timeout) {
    return state_->wait_for_matched(count, timeout);
  }
  EndpointStatus status() const { return state_->status(); }
  /// This writer's GUID (for a reader of the same topic that must accept only it).
  WriterGuid guid() const { return backend_->guid(); }
  const std::string& topic() const { return state_->topic(); }

 private:
  std::shared_ptr<detail::EndpointState> state_;
  std::unique_ptr<detail::WriterBackend> backend_;
};

}  // namespace gpgstack::transport
