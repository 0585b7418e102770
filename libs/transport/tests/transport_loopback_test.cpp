// Network safety: with the default config, every socket either vendor opens is
// bound to loopback, no multicast group is joined, and the vendors' own
// configuration variables (which a user might have set to something else) are not
// consulted.
#include "socket_inspection.hpp"
#include "transport_test_support.hpp"

#include <cstdlib>
#include <fstream>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;

namespace {

// Both vendors, a writer and a reader each, talking across vendors so that
// discovery and data sockets are all open.
void start_traffic(Participant& fast, Participant& cyclone) {
  const Qos qos = qos_profile("plan");
  auto fast_pub = fast.create_publisher<messages::Plan>("gpgstack_test/loopback/a", qos);
  auto cyc_sub = cyclone.create_subscriber<messages::Plan>("gpgstack_test/loopback/a", qos);
  auto cyc_pub = cyclone.create_publisher<messages::Plan>("gpgstack_test/loopback/b", qos);
  auto fast_sub = fast.create_subscriber<messages::Plan>("gpgstack_test/loopback/b", qos);
  // Both sides of both pairs: cross-vendor matching can be one-sided for a while,
  // and a volatile sample written before the reader's side matched is not resent.
  ASSERT_TRUE(fast_pub.wait_for_matched(1, kMatchTimeout));
  ASSERT_TRUE(cyc_pub.wait_for_matched(1, kMatchTimeout));
  ASSERT_TRUE(cyc_sub.wait_for_matched(1, kMatchTimeout));
  ASSERT_TRUE(fast_sub.wait_for_matched(1, kMatchTimeout));
  ASSERT_TRUE(fast_pub.write(messages::samples::plan(1)).ok);
  ASSERT_TRUE(cyc_pub.write(messages::samples::plan(2)).ok);
  ASSERT_TRUE(cyc_sub.take(kDataTimeout).has_value());
  ASSERT_TRUE(fast_sub.take(kDataTimeout).has_value());
}

void expect_all_loopback() {
  const auto sockets = own_ip_sockets();
  // Fast DDS opens at least 2 (metatraffic + user unicast) and Cyclone at least 3.
  EXPECT_GE(sockets.size(), 5u) << "the inspection found fewer sockets than DDS opens";
  for (const SocketInfo& s : sockets)
    EXPECT_TRUE(s.loopback) << s.table << " socket bound to " << s.local_address << ":" << s.port
                            << " is not on loopback";
  EXPECT_TRUE(joined_multicast_groups().empty())
      << "joined multicast group " << joined_multicast_groups().front();
}

// A UDP socket bound to the IPv4 wildcard address (−1 on failure).
int bind_wildcard_udp_socket() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

class Loopback : public DdsTest {};

TEST_F(Loopback, EverySocketOfBothVendorsIsBoundToLoopback) {
  start_traffic(participant(Vendor::FastDds), participant(Vendor::CycloneDds));
  if (HasFatalFailure()) return;
  expect_all_loopback();
}

TEST_F(Loopback, VendorConfigVariablesCannotWidenIt) {
  // What a user's shell might carry: Cyclone told to use multicast on any
  // interface, Fast DDS given a default profile with built-in (all-interface,
  // multicast, shared-memory) transports.
  const std::string fast_xml = ::testing::TempDir() + "gpgstack_hostile_fastdds.xml";
  std::ofstream(fast_xml)
      << "<?xml version=\"1.0\"?><dds xmlns=\"http://www.eprosima.com/XMLSchemas/"
         "fastRTPS_Profiles\"><profiles><participant profile_name=\"wide\" "
         "is_default_profile=\"true\"><rtps><useBuiltinTransports>true</useBuiltinTransports>"
         "</rtps></participant></profiles></dds>";
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", fast_xml.c_str(), 1);
  setenv("CYCLONEDDS_URI",
         "<General><AllowMulticast>true</AllowMulticast></General>"
         "<Discovery><Peers><Peer address=\"239.255.0.1\"/></Peers></Discovery>",
         1);
  start_traffic(participant(Vendor::FastDds), participant(Vendor::CycloneDds));
  if (HasFatalFailure()) return;
  expect_all_loopback();
}

TEST_F(Loopback, TheInspectionSeesAWildcardBind) {
  // Control for the tests above: without a participant (so without the bind guard)
  // a socket bound to 0.0.0.0 is reported as not loopback.
  const int fd = bind_wildcard_udp_socket();
  ASSERT_GE(fd, 0);
  bool found_wildcard = false;
  for (const SocketInfo& s : own_ip_sockets())
    if (s.local_address == "0.0.0.0") found_wildcard = true;
  close(fd);
  EXPECT_TRUE(found_wildcard);
}

TEST_F(Loopback, AfterALoopbackParticipantWildcardBindsBecomeLoopback) {
  participant(Vendor::CycloneDds);
  const int fd = bind_wildcard_udp_socket();
  ASSERT_GE(fd, 0);
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len), 0);
  close(fd);
  EXPECT_EQ(ntohl(bound.sin_addr.s_addr), INADDR_LOOPBACK);
}

TEST_F(Loopback, ANetworkParticipantIsRefusedNextToLoopbackOnes) {
  participant(Vendor::FastDds);
  ParticipantConfig wide;
  wide.vendor = Vendor::FastDds;
  wide.network.interfaces = {"10.1.2.3"};
  EXPECT_THROW(Participant::create(wide), TransportError);
}
