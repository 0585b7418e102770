#pragma once
// Turns a run-time MessageKind into the vendor's typed writer or reader class
// template instantiated for that kind's domain type.
#include "gpgstack/transport/detail/backend.hpp"
#include "gpgstack/transport/detail/reader_queue.hpp"
#include "gpgstack/transport/transport_error.hpp"

#include <memory>

namespace gpgstack::transport::detail {

template <class F>
decltype(auto) visit_kind(MessageKind kind, F&& f) {
  switch (kind) {
    case MessageKind::WorldState: return f(static_cast<messages::WorldState*>(nullptr));
    case MessageKind::Plan: return f(static_cast<messages::Plan*>(nullptr));
    case MessageKind::ParameterEstimates:
      return f(static_cast<messages::ParameterEstimates*>(nullptr));
    case MessageKind::VehicleParameters:
      return f(static_cast<messages::VehicleParameters*>(nullptr));
    case MessageKind::Telemetry: return f(static_cast<messages::Telemetry*>(nullptr));
  }
  throw TransportError("unknown message kind " + std::to_string(static_cast<int>(kind)));
}

template <template <class> class Writer, class Core>
std::unique_ptr<WriterBackend> make_writer_of_kind(MessageKind kind,
                                                   const std::shared_ptr<Core>& core,
                                                   const std::string& topic, const Qos& qos,
                                                   std::shared_ptr<EndpointState> state) {
  return visit_kind(kind, [&]<class T>(T*) -> std::unique_ptr<WriterBackend> {
    return std::make_unique<Writer<T>>(core, topic, qos, std::move(state));
  });
}

template <template <class> class Reader, class Core>
std::unique_ptr<ReaderBackend> make_reader_of_kind(MessageKind kind,
                                                   const std::shared_ptr<Core>& core,
                                                   const std::string& topic, const Qos& qos,
                                                   std::shared_ptr<EndpointState> queue) {
  return visit_kind(kind, [&]<class T>(T*) -> std::unique_ptr<ReaderBackend> {
    return std::make_unique<Reader<T>>(core, topic, qos,
                                       std::static_pointer_cast<ReaderQueue<T>>(std::move(queue)));
  });
}

}  // namespace gpgstack::transport::detail
