// Every message type through every vendor pair (Fast→Fast, Fast→Cyclone,
// Cyclone→Fast, Cyclone→Cyclone): what arrives equals what was sent, field by
// field, including a second sample with other values on the same endpoints.
#include "transport_test_support.hpp"

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;

template <class T>
class RoundTrip : public DdsTest {};

using MessageTypes =
    ::testing::Types<messages::WorldState, messages::Plan, messages::ParameterEstimates,
                     messages::VehicleParameters, messages::Telemetry>;
TYPED_TEST_SUITE(RoundTrip, MessageTypes);

TYPED_TEST(RoundTrip, EveryFieldOnEveryVendorPair) {
  using T = TypeParam;
  const Qos qos = qos_profile("telemetry");  // reliable, volatile, keep-last 16
  auto pairs = this->template every_vendor_pair<T>("data", qos);
  for (auto& p : pairs) {
    SCOPED_TRACE(std::string(to_string(p.writer)) + " -> " + to_string(p.reader));
    ASSERT_TRUE(p.pub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(p.sub->wait_for_matched(1, kMatchTimeout));
    for (int seed : {1, 2}) {
      const T sent = sample<T>(seed);
      const WriteResult written = p.pub->write(sent);
      ASSERT_TRUE(written.ok) << written.error;
      const std::optional<T> got = p.sub->take(kDataTimeout);
      ASSERT_TRUE(got.has_value()) << "nothing arrived (seed " << seed << ")";
      EXPECT_TRUE(*got == sent) << "seed " << seed << ": a field differs after the round trip";
    }
    EXPECT_EQ(p.sub->status().rejected, 0);
    EXPECT_EQ(p.pub->status().written, 2);
  }
}
