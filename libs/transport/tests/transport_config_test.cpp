// Config files, QoS profiles and participant settings: no DDS entity is created
// here, so these run outside the network namespace.
#include "gpgstack/config/config_error.hpp"
#include "gpgstack/transport/command_line.hpp"
#include "gpgstack/transport/config_file.hpp"
#include "gpgstack/transport/qos.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace gpgstack::transport;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& text) {
  try {
    load_participant_config(write_file("gpgstack_dds_config.yaml", text));
  } catch (const gpgstack::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DdsConfig, TheShippedDefaultIsLoopbackOnly) {
  const ParticipantConfig c =
      load_participant_config(std::string(GPGSTACK_CONFIG_DIR) + "/dds/loopback.yaml");
  EXPECT_TRUE(c.network.loopback_only());
  EXPECT_EQ(c.vendor, Vendor::CycloneDds);
  EXPECT_EQ(c.domain_id, 0);
  EXPECT_EQ(c.network.interfaces, NetworkConfig::loopback().interfaces);
  EXPECT_TRUE(NetworkConfig::loopback().loopback_only());
  EXPECT_TRUE(ParticipantConfig{}.network.loopback_only());
}

TEST(DdsConfig, TheExampleNetworkConfigIsNotLoopback) {
  const ParticipantConfig c = load_participant_config(std::string(GPGSTACK_CONFIG_DIR) +
                                                      "/dds/example-vehicle-network.yaml");
  EXPECT_FALSE(c.network.loopback_only());
  EXPECT_EQ(c.vendor, Vendor::FastDds);
  EXPECT_EQ(c.domain_id, 7);
}

TEST(DdsConfig, BadFilesNameFileLineAndKey) {
  std::string e = load_error("dds:\n  vendor: opendds\n");
  EXPECT_NE(e.find(":2: dds.vendor"), std::string::npos) << e;
  EXPECT_NE(e.find("opendds"), std::string::npos) << e;
  e = load_error("dds:\n  vendor: fastdds\nnetwork:\n  interfaces: [127.0.0.300]\n");
  EXPECT_NE(e.find("interfaces[0]"), std::string::npos) << e;
  e = load_error("network:\n  multicastt: false\n");
  EXPECT_NE(e.find(":2: network.multicastt: unknown key"), std::string::npos) << e;
  e = load_error("network:\n  peers: 127.0.0.1\n");
  EXPECT_NE(e.find(":2: network.peers: expected a list"), std::string::npos) << e;
  e = load_error("dds:\n  domain_id: 999\n");
  EXPECT_NE(e.find(":2: dds.domain_id: 999 is out of range [0, 232]"), std::string::npos) << e;
  e = load_error("dds:\n  domain_id: 2.5\n");
  EXPECT_NE(e.find(":2: dds.domain_id: 2.5 is not an integer"), std::string::npos) << e;
  e = load_error("dds:\n  vendor: fastdds\n  vendor: cyclonedds\n");
  EXPECT_NE(e.find(":3: dds.vendor: given twice"), std::string::npos) << e;
  e = load_error("dds:\n  vendro: fastdds\n");
  EXPECT_NE(e.find(":2: dds.vendro: unknown key (expected vendor, domain_id, name)"),
            std::string::npos)
      << e;
  e = load_error("dsd:\n  vendor: fastdds\n");
  EXPECT_NE(e.find(":1: dsd: unknown key (expected dds, network, security)"), std::string::npos)
      << e;
  e = load_error("dds: [unclosed\n");
  EXPECT_FALSE(e.empty());
  e = load_error("network:\n  interfaces: [239.255.0.1]\n");
  EXPECT_NE(e.find("must be a unicast address"), std::string::npos) << e;
  EXPECT_THROW(load_participant_config("/nonexistent/gpgstack.yaml"),
               gpgstack::config::ConfigError);
  e = "";
  try {
    load_participant_config("/dev/zero");
  } catch (const gpgstack::config::ConfigError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find("/dev/zero:0: (file): longer than the limit"), std::string::npos) << e;
}

TEST(DdsConfig, TextReadsAsTheFileItStandsFor) {
  const std::string text =
      "dds:\n  vendor: fastdds\n  domain_id: 4\nsecurity:\n  fleet: ../fleet\n  identity: red\n";
  const ParticipantConfig c = parse_participant_config(text, "/etc/gpgstack/dds/vehicle.yaml");
  EXPECT_EQ(c.vendor, Vendor::FastDds);
  EXPECT_EQ(c.domain_id, 4);
  ASSERT_TRUE(c.security.has_value());
  EXPECT_EQ(c.security->fleet, "/etc/gpgstack/fleet");  // relative to the origin's folder
  EXPECT_EQ(c.security->identity, "red");
  try {
    parse_participant_config("dds:\n  domain_id: 999\n", "received.yaml");
    FAIL() << "accepted domain 999";
  } catch (const gpgstack::config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "received.yaml:2: dds.domain_id: 999 is out of range [0, 232]");
  }
}

TEST(DdsConfig, CommandLineOverridesTheFileVendor) {
  DdsCommandLine options;
  options.config_file = std::string(GPGSTACK_CONFIG_DIR) + "/dds/loopback.yaml";
  options.vendor = "fastdds";
  const ParticipantConfig c = participant_config(options, "planner");
  EXPECT_EQ(c.vendor, Vendor::FastDds);
  EXPECT_EQ(c.name, "planner");
  EXPECT_TRUE(c.network.loopback_only());
  EXPECT_THROW(parse_vendor("rti"), std::invalid_argument);
}

TEST(QosProfiles, NamedProfilesHaveTheDocumentedPolicies) {
  using namespace std::chrono_literals;
  const Qos state = qos_profile("state");
  EXPECT_EQ(state.reliability, Reliability::BestEffort);
  EXPECT_EQ(state.deadline, 300ms);
  const Qos plan = qos_profile("plan");
  EXPECT_EQ(plan.reliability, Reliability::Reliable);
  EXPECT_EQ(plan.history_depth, 1);
  EXPECT_EQ(plan.deadline, 300ms);
  for (const char* name : {"estimates", "vehicle_parameters"}) {
    const Qos q = qos_profile(name);
    EXPECT_EQ(q.reliability, Reliability::Reliable) << name;
    EXPECT_EQ(q.durability, Durability::TransientLocal) << name;
  }
  EXPECT_THROW(qos_profile("fast"), std::invalid_argument);
  Qos bad;
  bad.history_depth = 0;
  EXPECT_NE(bad.check().find("history_depth"), std::string::npos);
}

TEST(Participants, BadSettingsAreRefusedBeforeAnyDdsEntity) {
  ParticipantConfig c;
  c.domain_id = -1;
  EXPECT_THROW(Participant::create(c), std::invalid_argument);
  c = {};
  c.network.peers.clear();
  EXPECT_THROW(Participant::create(c), std::invalid_argument);
  c = {};
  c.network.max_participants = 0;
  EXPECT_THROW(Participant::create(c), std::invalid_argument);
}
