// Trust per sender on the wire: a reader of a single-source topic accepts one
// writer per key and refuses and counts every other writer's valid samples, on
// every vendor pair (the foreign writer on either vendor too). The GUID a reader
// sees is the one the writer reports (Publisher::guid), across vendors.
#include "transport_test_support.hpp"

#include <atomic>
#include <thread>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;
using namespace std::chrono_literals;

namespace {

class WriterTrustTest : public DdsTest {
 protected:
  // Collects what arrives, and the ForeignWriter events, on the DDS thread.
  struct Seen {
    std::mutex mutex;
    std::vector<messages::Plan> plans;
    std::vector<std::string> foreign_details;
  };

  static messages::Plan plan(int vehicle, std::uint64_t cycle, double accel) {
    messages::Plan p = sample<messages::Plan>(1);
    p.vehicle_id = vehicle;
    p.cycle = cycle;
    for (std::size_t i = 0; i < p.inputs.size(); i += 2) p.inputs[i] = accel;
    return p;
  }

  static bool wait_until(const std::function<bool()>& done, std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(5ms);
    }
    return true;
  }
};

}  // namespace

TEST_F(WriterTrustTest, AForgedPlanFromASecondWriterIsRefusedAndCountedOnEveryVendorPair) {
  const Qos qos = qos_profile("plan");
  for (Vendor real_vendor : kVendors)
    for (Vendor reader_vendor : kVendors)
      for (Vendor forger_vendor : kVendors) {
        SCOPED_TRACE(std::string("planner ") + to_string(real_vendor) + ", reader " +
                     to_string(reader_vendor) + ", forger " + to_string(forger_vendor));
        const std::string topic =
            test_topic(std::string("plan_") + to_string(forger_vendor), real_vendor, reader_vendor);
        auto seen = std::make_shared<Seen>();
        SubscriberOptions<messages::Plan> options;
        options.on_message = [seen](const messages::Plan& p) {
          std::lock_guard lock(seen->mutex);
          seen->plans.push_back(p);
        };
        options.on_event = [seen](const Event& e) {
          if (e.kind != EventKind::ForeignWriter) return;
          std::lock_guard lock(seen->mutex);
          seen->foreign_details.push_back(e.detail);
        };
        auto reader = participant(reader_vendor, 1)
                          .create_subscriber<messages::Plan>(topic, qos, std::move(options));
        auto real = participant(real_vendor, 0).create_publisher<messages::Plan>(topic, qos);
        auto forger = participant(forger_vendor, 2).create_publisher<messages::Plan>(topic, qos);
        ASSERT_TRUE(real.wait_for_matched(1, kMatchTimeout));
        ASSERT_TRUE(forger.wait_for_matched(1, kMatchTimeout));
        ASSERT_TRUE(reader.wait_for_matched(2, kMatchTimeout));
        ASSERT_NE(real.guid(), forger.guid());

        // Each cycle: the real plan, then a forged one for the same car and cycle
        // (full throttle), as the attack that drove red into blue did.
        constexpr int kCycles = 5;
        for (int c = 0; c < kCycles; ++c) {
          ASSERT_TRUE(real.write(plan(0, c, 0.1)).ok);
          ASSERT_TRUE(wait_until(
              [&] {
                std::lock_guard lock(seen->mutex);
                return seen->plans.size() == static_cast<std::size_t>(c + 1);
              },
              kDataTimeout));
          ASSERT_TRUE(forger.write(plan(0, c, 2.0)).ok);
          // Refused before the next real plan is written: in a reader's keep-last-1
          // cache a later sample of the key replaces one not yet taken, whoever
          // wrote it (a flooding forger can make real plans be lost, though never
          // applied; DDS Security's access control is what keeps it off the topic).
          ASSERT_TRUE(wait_until([&] { return reader.status().foreign == c + 1; }, kDataTimeout));
        }
        // A plan of another vehicle from the second writer is its own key: accepted.
        ASSERT_TRUE(forger.write(plan(1, 0, 0.5)).ok);
        ASSERT_TRUE(wait_until(
            [&] {
              std::lock_guard lock(seen->mutex);
              return seen->plans.size() == kCycles + 1;
            },
            kDataTimeout));
        std::this_thread::sleep_for(100ms);  // nothing else may arrive

        std::lock_guard lock(seen->mutex);
        ASSERT_EQ(seen->plans.size(), static_cast<std::size_t>(kCycles + 1));
        for (int c = 0; c < kCycles; ++c) {
          EXPECT_EQ(seen->plans[c].vehicle_id, 0);
          EXPECT_EQ(seen->plans[c].inputs[0], 0.1) << "cycle " << c << ": a forged plan arrived";
        }
        EXPECT_EQ(seen->plans.back().vehicle_id, 1);
        const EndpointStatus s = reader.status();
        EXPECT_EQ(s.foreign, kCycles);
        EXPECT_EQ(s.rejected, 0);
        EXPECT_EQ(s.received, kCycles + 1);
        // The reader names the forger by the GUID the forger's own vendor reports,
        // and the holder by the real writer's.
        EXPECT_EQ(s.last_foreign_writer, forger.guid().to_string());
        ASSERT_EQ(seen->foreign_details.size(), static_cast<std::size_t>(kCycles));
        EXPECT_NE(seen->foreign_details[0].find(real.guid().to_string()), std::string::npos)
            << seen->foreign_details[0];
      }
}

TEST_F(WriterTrustTest, AReaderGivenItsOnlyWriterRefusesEveryOther) {
  // Perception watching its own world-state topic for a second source.
  const Qos qos = qos_profile("telemetry");  // reliable: every sample counts
  for (Vendor own : kVendors)
    for (Vendor other : kVendors) {
      SCOPED_TRACE(std::string("own ") + to_string(own) + ", other " + to_string(other));
      const std::string topic = test_topic("world", own, other);
      auto mine = participant(own, 0).create_publisher<messages::WorldState>(topic, qos);
      SubscriberOptions<messages::WorldState> options;
      options.trust = WriterTrust::only_writer(mine.guid());
      auto echo = participant(own, 0).create_subscriber<messages::WorldState>(topic, qos, options);
      auto second = participant(other, 2).create_publisher<messages::WorldState>(topic, qos);
      ASSERT_TRUE(echo.wait_for_matched(2, kMatchTimeout));
      ASSERT_TRUE(second.wait_for_matched(1, kMatchTimeout));
      ASSERT_TRUE(mine.write(sample<messages::WorldState>(1)).ok);
      ASSERT_TRUE(echo.take(kDataTimeout).has_value());
      ASSERT_TRUE(second.write(sample<messages::WorldState>(1)).ok);  // an exact copy
      ASSERT_TRUE(wait_until([&] { return echo.status().foreign == 1; }, kDataTimeout));
      EXPECT_FALSE(echo.take().has_value());
      EXPECT_EQ(echo.status().last_foreign_writer, second.guid().to_string());
    }
}

TEST_F(WriterTrustTest, TelemetryAcceptsEveryWriter) {
  const Qos qos = qos_profile("telemetry");
  const std::string topic = test_topic("telemetry", Vendor::FastDds, Vendor::CycloneDds);
  auto reader =
      participant(Vendor::CycloneDds, 1).create_subscriber<messages::Telemetry>(topic, qos);
  auto a = participant(Vendor::FastDds, 0).create_publisher<messages::Telemetry>(topic, qos);
  auto b = participant(Vendor::CycloneDds, 2).create_publisher<messages::Telemetry>(topic, qos);
  ASSERT_TRUE(reader.wait_for_matched(2, kMatchTimeout));
  ASSERT_TRUE(a.wait_for_matched(1, kMatchTimeout));
  ASSERT_TRUE(b.wait_for_matched(1, kMatchTimeout));
  ASSERT_TRUE(a.write(sample<messages::Telemetry>(1)).ok);
  ASSERT_TRUE(b.write(sample<messages::Telemetry>(2)).ok);
  EXPECT_TRUE(reader.take(kDataTimeout).has_value());
  EXPECT_TRUE(reader.take(kDataTimeout).has_value());
  EXPECT_EQ(reader.status().foreign, 0);
}
