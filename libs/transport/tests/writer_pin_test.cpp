// WriterPin, the table behind one-writer-per-key readers, without DDS: who holds
// a key, when it is released, how the table stays bounded.
#include "gpgstack/transport/detail/writer_pin.hpp"

#include <gtest/gtest.h>

using namespace gpgstack::transport;
using detail::WriterPin;
using namespace std::chrono_literals;

namespace {

WriterGuid guid(std::uint8_t id) {
  WriterGuid g;
  g.bytes[0] = 0x01;
  g.bytes[15] = id;
  return g;
}

const WriterPin::Clock::time_point t0{};

}  // namespace

TEST(WriterGuid, PrintsPrefixAndEntityInHex) {
  WriterGuid g;
  for (std::size_t i = 0; i < 16; ++i) g.bytes[i] = static_cast<std::uint8_t>(i * 17);
  EXPECT_EQ(g.to_string(), "00112233.44556677.8899aabb|ccddeeff");
  EXPECT_FALSE(g.empty());
  EXPECT_TRUE(WriterGuid{}.empty());
}

TEST(WriterPin, AnyWriterAcceptsEveryone) {
  WriterPin pin(WriterTrust::any_writer());
  EXPECT_TRUE(pin.admit(0, guid(1), t0).accepted);
  EXPECT_TRUE(pin.admit(0, guid(2), t0).accepted);
}

TEST(WriterPin, TheFirstWriterOfAKeyHoldsItWhileItDelivers) {
  WriterPin pin(WriterTrust::one_per_key(1s));
  EXPECT_TRUE(pin.admit(7, guid(1), t0).accepted);
  const WriterPin::Verdict other = pin.admit(7, guid(2), t0 + 100ms);
  EXPECT_FALSE(other.accepted);
  EXPECT_EQ(other.holder, guid(1));
  EXPECT_FALSE(other.table_full);
  // The holder keeps delivering every 200 ms: the other writer never gets in.
  for (int k = 1; k <= 20; ++k) {
    EXPECT_TRUE(pin.admit(7, guid(1), t0 + k * 200ms).accepted);
    EXPECT_FALSE(pin.admit(7, guid(2), t0 + k * 200ms + 1ms).accepted) << "cycle " << k;
  }
}

TEST(WriterPin, KeysAreHeldIndependently) {
  WriterPin pin(WriterTrust::one_per_key(1s));
  EXPECT_TRUE(pin.admit(0, guid(1), t0).accepted);
  EXPECT_TRUE(pin.admit(1, guid(2), t0).accepted);  // another car's planner
  EXPECT_FALSE(pin.admit(0, guid(2), t0).accepted);
  EXPECT_FALSE(pin.admit(1, guid(1), t0).accepted);
}

TEST(WriterPin, ASilentWriterIsReleasedAfterTheReleaseTime) {
  // A killed and restarted process writes with a new GUID.
  WriterPin pin(WriterTrust::one_per_key(1s));
  EXPECT_TRUE(pin.admit(0, guid(1), t0).accepted);
  EXPECT_FALSE(pin.admit(0, guid(2), t0 + 1s).accepted);  // not silent for more than 1 s yet
  EXPECT_TRUE(pin.admit(0, guid(2), t0 + 1s + 1ms).accepted);
  // Now the new writer holds it, and the old one is the foreign one.
  const WriterPin::Verdict old = pin.admit(0, guid(1), t0 + 1200ms);
  EXPECT_FALSE(old.accepted);
  EXPECT_EQ(old.holder, guid(2));
}

TEST(WriterPin, OnlyWriterAcceptsThatWriterAloneAndNeverReleases) {
  WriterPin pin(WriterTrust::only_writer(guid(9)));
  EXPECT_FALSE(pin.admit(0, guid(1), t0).accepted);
  EXPECT_TRUE(pin.admit(0, guid(9), t0).accepted);
  EXPECT_TRUE(pin.admit(5, guid(9), t0).accepted);
  const WriterPin::Verdict v = pin.admit(0, guid(1), t0 + 24h);
  EXPECT_FALSE(v.accepted);
  EXPECT_EQ(v.holder, guid(9));
}

TEST(WriterPin, AFullTableRefusesNewKeysUntilAHolderFallsSilent) {
  WriterPin pin(WriterTrust::one_per_key(1s));
  for (std::size_t k = 0; k < WriterPin::kMaxKeys; ++k)
    ASSERT_TRUE(pin.admit(static_cast<std::int64_t>(k), guid(1), t0).accepted);
  const WriterPin::Verdict full = pin.admit(1000, guid(2), t0 + 500ms);
  EXPECT_FALSE(full.accepted);
  EXPECT_TRUE(full.table_full);
  // Every holder but key 3's keeps delivering; key 3's slot is the one reused.
  for (std::size_t k = 0; k < WriterPin::kMaxKeys; ++k)
    if (k != 3) {
      ASSERT_TRUE(pin.admit(static_cast<std::int64_t>(k), guid(1), t0 + 900ms).accepted);
    }
  EXPECT_TRUE(pin.admit(1000, guid(2), t0 + 1500ms).accepted);
  EXPECT_FALSE(pin.admit(1000, guid(1), t0 + 1500ms).accepted);
  // Key 3 is a new key again, and the table is full of live holders.
  EXPECT_TRUE(pin.admit(3, guid(2), t0 + 1500ms).table_full);
}
