#pragma once
// Shared by the transport tests: the guard that they run in a private network
// namespace, participants of both vendors, and typed sample makers.
#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/private_network_namespace.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gpgstack::transport::testing {

using namespace std::chrono_literals;

/// Discovery over unicast usually takes milliseconds but has been seen to take
/// about 3.5 s (one Fast DDS announcement period); allow well beyond that.
inline constexpr auto kMatchTimeout = 15s;
inline constexpr auto kDataTimeout = 10s;

inline const Vendor kVendors[] = {Vendor::FastDds, Vendor::CycloneDds};

/// A name for a topic unique to this test and vendor pair.
inline std::string test_topic(const std::string& what, Vendor writer, Vendor reader) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string topic = std::string("gpgstack_test/") + info->test_suite_name() + "/" + info->name() +
                      "/" + what + "/" + to_string(writer) + "_to_" + to_string(reader);
  for (char& c : topic)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '/') c = '_';
  return topic;
}

/// Base fixture: refuses to start DDS outside a private network namespace.
class DdsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(in_private_network_namespace())
        << "DDS tests must run inside a private network namespace: run them through "
           "ctest or tests/netns/run-in-private-netns.sh";
  }

  /// A writer and a reader of one topic, on the given vendors.
  template <class T>
  struct EndpointPair {
    Vendor writer, reader;
    std::unique_ptr<Publisher<T>> pub;
    std::unique_ptr<Subscriber<T>> sub;
  };

  /// One pair per vendor pair (Fast→Fast, Fast→Cyclone, Cyclone→Fast,
  /// Cyclone→Cyclone), each on its own topic "<what>/<writer>_to_<reader>", the
  /// writer on participant slot 0 and the reader on slot 1. All endpoints are made
  /// before any wait, so the four discoveries run at the same time.
  template <class T>
  std::vector<EndpointPair<T>> every_vendor_pair(const std::string& what, const Qos& qos) {
    std::vector<EndpointPair<T>> pairs;
    for (Vendor w : kVendors)
      for (Vendor r : kVendors) {
        const std::string topic = test_topic(what, w, r);
        EndpointPair<T> p{w, r, nullptr, nullptr};
        p.sub = std::make_unique<Subscriber<T>>(
            participant(r, 1).template create_subscriber<T>(topic, qos));
        p.pub = std::make_unique<Publisher<T>>(
            participant(w, 0).template create_publisher<T>(topic, qos));
        pairs.push_back(std::move(p));
      }
    return pairs;
  }

  /// A participant of `vendor`, one per (vendor, slot), created on first use.
  Participant& participant(Vendor vendor, int slot = 0) {
    auto& p = participants_[{vendor, slot}];
    if (!p) {
      ParticipantConfig config;
      config.vendor = vendor;
      config.name = std::string("test-") + to_string(vendor) + "-" + std::to_string(slot);
      p = Participant::create(config);
    }
    return *p;
  }

 private:
  std::map<std::pair<Vendor, int>, std::unique_ptr<Participant>> participants_;
};

template <class T>
T sample(int seed);
template <>
inline messages::WorldState sample(int seed) {
  return messages::samples::world_state(seed);
}
template <>
inline messages::Plan sample(int seed) {
  return messages::samples::plan(seed);
}
template <>
inline messages::ParameterEstimates sample(int seed) {
  return messages::samples::parameter_estimates(seed);
}
template <>
inline messages::VehicleParameters sample(int seed) {
  return messages::samples::vehicle_parameters(seed);
}
template <>
inline messages::Telemetry sample(int seed) {
  return messages::samples::telemetry(seed);
}

}  // namespace gpgstack::transport::testing
