#pragma once
// The ping and pong through Cyclone DDS's own C API, with the generated types and
// QoS the transport uses: dds_write, and a data-available listener that takes
// with loans (dds_take). The baseline ours is compared with.
#include "echo_waiter.hpp"
#include "ping_pong_sides.hpp"
#include "raw_cyclone_core.hpp"
#include "raw_cyclone_endpoints.hpp"

#include "cyclonedds/cyclone_conversions.hpp"
#include "cyclonedds/cyclone_core.hpp"

#include <dds/dds.h>

#include <atomic>
#include <cstdint>

namespace gpgstack::transport::bench {

namespace tc = gpgstack::transport::cyclonedds;

template <class T>
class RawCyclonePing final : public PingSide {
 public:
  using Binding = tc::CycloneBinding<T>;
  using Sample = typename Binding::Sample;

  RawCyclonePing(const Setup& s, EchoWaiter& waiter, const T& message)
      : core_(s, Binding::descriptor()), waiter_(waiter), message_(message) {
    tx_ = outbound_.fill(message_);  // setup only; tx_ borrows message_'s storage
    writer_ = cyclone_writer(core_.participant(), core_.ping_topic(), s.qos);
    reader_ = cyclone_reader(core_.participant(), core_.pong_topic(), s.qos, this, &on_data);
  }
  ~RawCyclonePing() override { dds_delete(reader_); }  // waits for a running listener

  bool matched() override {
    dds_publication_matched_status_t w{};
    dds_subscription_matched_status_t r{};
    dds_get_publication_matched_status(writer_, &w);
    dds_get_subscription_matched_status(reader_, &r);
    return w.current_count >= 1 && r.current_count >= 1;
  }
  bool send(std::uint64_t seq) override {
    tx_.cycle = seq;
    if (const dds_return_t rc = dds_write(writer_, &tx_); rc < 0) {
      error_ = "raw Cyclone DDS write failed: " + tc::cyclone_error(rc);
      return false;
    }
    return true;
  }

 private:
  static void on_data(dds_entity_t reader, void* arg) {
    auto& self = *static_cast<RawCyclonePing*>(arg);
    take_loaned<Sample>(reader, [&](const Sample& echo) { self.waiter_.on_echo(echo.cycle); });
  }

  RawCycloneCore core_;
  EchoWaiter& waiter_;
  T message_;
  tc::CycloneOutbound<T> outbound_;
  Sample tx_{};
  dds_entity_t writer_ = -1;
  dds_entity_t reader_ = -1;
};

template <class T>
class RawCyclonePong final : public PongSide {
 public:
  using Binding = tc::CycloneBinding<T>;
  using Sample = typename Binding::Sample;

  explicit RawCyclonePong(const Setup& s) : core_(s, Binding::descriptor()) {
    writer_ = cyclone_writer(core_.participant(), core_.pong_topic(), s.qos);
    reader_ = cyclone_reader(core_.participant(), core_.ping_topic(), s.qos, this, &on_data);
  }
  ~RawCyclonePong() override { dds_delete(reader_); }
  std::int64_t failed_echoes() const override { return failed_.load(); }

 private:
  static void on_data(dds_entity_t reader, void* arg) {
    auto& self = *static_cast<RawCyclonePong*>(arg);
    take_loaned<Sample>(reader, [&](const Sample& ping) {
      if (dds_write(self.writer_, &ping) < 0) ++self.failed_;
    });
  }

  RawCycloneCore core_;
  dds_entity_t writer_ = -1;
  dds_entity_t reader_ = -1;
  std::atomic<std::int64_t> failed_{0};
};

}  // namespace gpgstack::transport::bench
