#pragma once
// The ping and pong through gpgstack's transport: Participant::create /
// create_publisher<T> / create_subscriber<T> with SubscriberOptions::on_message,
// so that what is measured includes the conversion and validation of every message.
#include "echo_waiter.hpp"
#include "ping_pong_sides.hpp"

#include "gpgstack/transport/participant.hpp"

#include <atomic>
#include <cstdint>
#include <memory>

namespace gpgstack::transport::bench {

/// A loopback-only participant of `vendor`, like the raw cases' participants.
gt::ParticipantConfig our_config(gt::Vendor vendor, const Setup& s);

template <class T>
class OurPing final : public PingSide {
 public:
  OurPing(gt::Vendor vendor, const Setup& s, EchoWaiter& waiter, const T& message)
      : message_(message),
        participant_(gt::Participant::create(our_config(vendor, s))),
        publisher_(participant_->create_publisher<T>(s.ping_topic, s.qos)),
        subscriber_(participant_->create_subscriber<T>(
            s.pong_topic, s.qos,
            gt::SubscriberOptions<T>{
                {}, [&waiter](const T& echo) { waiter.on_echo(echo.cycle); }, 16})) {}

  bool matched() override {
    return publisher_.status().matched >= 1 && subscriber_.status().matched >= 1;
  }
  bool send(std::uint64_t seq) override {
    message_.cycle = seq;
    if (gt::WriteResult r = publisher_.write(message_); !r) {
      error_ = r.error;
      return false;
    }
    return true;
  }

 private:
  T message_;
  std::unique_ptr<gt::Participant> participant_;
  gt::Publisher<T> publisher_;
  gt::Subscriber<T> subscriber_;  // destroyed first: no callback outlives the waiter's user
};

template <class T>
class OurPong final : public PongSide {
 public:
  OurPong(gt::Vendor vendor, const Setup& s)
      : participant_(gt::Participant::create(our_config(vendor, s))),
        publisher_(participant_->create_publisher<T>(s.pong_topic, s.qos)),
        subscriber_(participant_->create_subscriber<T>(
            s.ping_topic, s.qos,
            gt::SubscriberOptions<T>{{},
                                     [this](const T& ping) {
                                       if (!publisher_.write(ping)) ++failed_;
                                     },
                                     16})) {}
  std::int64_t failed_echoes() const override { return failed_.load(); }

 private:
  std::atomic<std::int64_t> failed_{0};
  std::unique_ptr<gt::Participant> participant_;
  gt::Publisher<T> publisher_;
  gt::Subscriber<T> subscriber_;
};

}  // namespace gpgstack::transport::bench
