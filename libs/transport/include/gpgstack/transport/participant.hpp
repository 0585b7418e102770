#pragma once
// A DDS domain participant of either vendor behind one typed interface.
//
//   ParticipantConfig config;                 // loopback only, domain 0
//   config.vendor = parse_vendor("cyclonedds");
//   auto participant = Participant::create(config);
//   auto plans = participant->create_publisher<messages::Plan>(
//       MessageTraits<messages::Plan>::default_topic, qos_profile("plan"));
//
// Endpoints may outlive the Participant object: they keep the vendor participant
// alive until they are destroyed.
#include "gpgstack/transport/detail/backend.hpp"
#include "gpgstack/transport/detail/participant_events.hpp"
#include "gpgstack/transport/participant_config.hpp"
#include "gpgstack/transport/publisher.hpp"
#include "gpgstack/transport/subscriber.hpp"
#include "gpgstack/transport/transport_error.hpp"
#include "gpgstack/transport/writer_trust.hpp"

#include <memory>
#include <string>

namespace gpgstack::transport {

template <class T>
struct SubscriberOptions {
  EventHandler on_event;
  /// Called on a DDS thread for every valid message; when empty, messages are
  /// queued for take() instead.
  std::function<void(const T&)> on_message;
  std::size_t queue_depth = 16;
  /// Which writers are accepted (writer_trust.hpp): by default the topic's rule
  /// for T (one writer per key for world states, plans and estimates).
  WriterTrust trust = default_trust<T>();
};

class Participant {
 public:
  /// Throws std::invalid_argument for a bad config, TransportError when the vendor
  /// refuses to create the participant.
  static std::unique_ptr<Participant> create(const ParticipantConfig& config);

  Vendor vendor() const { return config_.vendor; }
  const ParticipantConfig& config() const { return config_; }
  /// Whether the participant authenticates with a fleet identity.
  bool secure() const { return config_.security && config_.security->authenticated(); }
  /// Its security counters (all zero for a plain participant).
  SecurityStatus security_status() const { return events_->status(); }

  template <class T>
  Publisher<T> create_publisher(const std::string& topic, const Qos& qos,
                                EventHandler on_event = {}) {
    check_endpoint(topic, qos);
    auto state = std::make_shared<detail::EndpointState>(topic, std::move(on_event));
    auto writer = backend_->make_writer(MessageTraits<T>::kind, topic, qos, state);
    return Publisher<T>(std::move(state), std::move(writer));
  }

  template <class T>
  Subscriber<T> create_subscriber(const std::string& topic, const Qos& qos,
                                  SubscriberOptions<T> options = {}) {
    check_endpoint(topic, qos);
    auto queue = std::make_shared<detail::ReaderQueue<T>>(
        topic, std::move(options.on_event), std::move(options.on_message),
        std::max<std::size_t>(options.queue_depth, 1), options.trust);
    auto reader = backend_->make_reader(MessageTraits<T>::kind, topic, qos, queue);
    return Subscriber<T>(std::move(queue), std::move(reader));
  }

 private:
  Participant(ParticipantConfig config, std::shared_ptr<detail::ParticipantEvents> events,
              std::unique_ptr<detail::ParticipantBackend> backend)
      : config_(std::move(config)), events_(std::move(events)), backend_(std::move(backend)) {}
  static void check_endpoint(const std::string& topic, const Qos& qos);

  ParticipantConfig config_;
  std::shared_ptr<detail::ParticipantEvents> events_;
  std::unique_ptr<detail::ParticipantBackend> backend_;
};

}  // namespace gpgstack::transport
