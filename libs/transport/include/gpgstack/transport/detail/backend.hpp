#pragma once
// What a vendor implements: a participant that makes writers and readers for the
// message kinds. Writers take a pointer to the domain message of their kind; readers
// push converted samples, with the GUID of the writer of each, into their
// ReaderQueue.
#include "gpgstack/transport/detail/endpoint_state.hpp"
#include "gpgstack/transport/message_kind.hpp"
#include "gpgstack/transport/qos.hpp"
#include "gpgstack/transport/writer_guid.hpp"

#include <memory>
#include <string>

namespace gpgstack::transport::detail {

class WriterBackend {
 public:
  virtual ~WriterBackend() = default;
  /// Converts *message (the domain type of the writer's kind) and writes it.
  /// Returns the vendor's error, empty on success.
  virtual std::string write(const void* message) = 0;
  /// The writer's RTPS GUID, as its readers see it.
  virtual WriterGuid guid() const = 0;
};

class ReaderBackend {
 public:
  virtual ~ReaderBackend() = default;
};

class ParticipantBackend {
 public:
  virtual ~ParticipantBackend() = default;
  /// `state` receives the writer's events. Throws TransportError.
  virtual std::unique_ptr<WriterBackend> make_writer(MessageKind kind, const std::string& topic,
                                                     const Qos& qos,
                                                     std::shared_ptr<EndpointState> state) = 0;
  /// `queue` is the ReaderQueue<T> of the kind's domain type T. Throws TransportError.
  virtual std::unique_ptr<ReaderBackend> make_reader(MessageKind kind, const std::string& topic,
                                                     const Qos& qos,
                                                     std::shared_ptr<EndpointState> queue) = 0;
};

}  // namespace gpgstack::transport::detail
