// DDS Security on the shared-parameters topics, per vendor: a car with a valid
// fleet identity exchanges its parameters; a participant without security, with
// an identity of another CA, with permissions signed by another CA, without
// publish permission or with an expired certificate gets nothing accepted, and
// the counters or errors that show it are checked. Also a value naming another
// car than the identity that may write its topic (item 3 of issue 12 with security on).
//
// The fleets are made by deploy/make-fleet-pki.sh in a temporary folder; every
// participant runs in this process, inside the test's private network namespace.
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/shared_parameters_link.hpp"
#include "gpgstack/transport/private_network_namespace.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <sys/wait.h>
#include <chrono>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace gpgstack;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const scenario::Scenario& scene() {
  static const scenario::Scenario s = scenario::load_scenario(
      std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging-two-autonomous.yaml");
  return s;
}
int id(const std::string& name) { return scene().game.vehicle_index(name); }

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Three fleets: the fleet (red, yellow, the observer monitor and an expired
// identity old), another fleet with its own CA (red), and a fleet folder whose
// red has the fleet's identity but permissions signed by the other CA.
struct Fleets {
  fs::path root, fleet, other, mixed;
};

fs::path fleets_root() {
  return fs::path(::testing::TempDir()) / ("gpgstack-v2v-" + std::to_string(::getpid()));
}

// The fleets hold private keys: removed when the tests end.
class RemoveFleets : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(fleets_root()); }
};
[[maybe_unused]] ::testing::Environment* const remove_fleets =
    ::testing::AddGlobalTestEnvironment(new RemoveFleets);

const Fleets& fleets() {
  static const Fleets f = [] {
    Fleets x;
    x.root = fleets_root();
    fs::remove_all(x.root);
    fs::create_directories(x.root);
    x.fleet = x.root / "fleet";
    x.other = x.root / "other";
    x.mixed = x.root / "mixed";
    const std::string script = std::string(GPGSTACK_SOURCE_DIR) + "/deploy/make-fleet-pki.sh";
    auto run = [](const std::string& cmd) {
      if (std::system((cmd + " >/dev/null").c_str()) != 0)
        throw std::runtime_error("failed: " + cmd);
    };
    run(script + " --out " + x.fleet.string() + " --vehicles red,yellow --observers monitor");
    run(script + " --out " + x.fleet.string() +
        " --vehicles old --not-before 20200101000000Z --not-after 20210101000000Z");
    run(script + " --out " + x.other.string() + " --vehicles red");
    fs::create_directories(x.mixed / "vehicles" / "red");
    fs::copy(x.fleet / "ca", x.mixed / "ca", fs::copy_options::recursive);
    fs::copy(x.fleet / "governance.p7s", x.mixed / "governance.p7s");
    for (const char* file : {"identity.pem", "identity_key.pem"})
      fs::copy(x.fleet / "vehicles" / "red" / file, x.mixed / "vehicles" / "red" / file);
    fs::copy(x.other / "vehicles" / "red" / "permissions.p7s",
             x.mixed / "vehicles" / "red" / "permissions.p7s");
    return x;
  }();
  return f;
}

// What the sender process printed and its exit code.
struct Sent {
  int code = -1;
  std::string out;
  int count(const std::string& word) const {  // the number after `word` in its last line
    const std::size_t at = out.find(word + " ");
    return at == std::string::npos ? -1 : std::atoi(out.c_str() + at + word.size() + 1);
  }
};

class V2vSecurity : public ::testing::TestWithParam<transport::Vendor> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(transport::in_private_network_namespace()) << "run through the netns runner";
    log_ = std::make_shared<spdlog::logger>("v2v", std::make_shared<spdlog::sinks::null_sink_mt>());
  }
  const char* vendor() const { return transport::to_string(GetParam()); }

  // Yellow, the receiving car, in this process: its link reads red's topic.
  void start_yellow() {
    transport::ParticipantConfig c;
    c.vendor = GetParam();
    c.name = "v2v-yellow";
    c.security = transport::SecurityConfig{
        .fleet = fleets().fleet.string(), .identity = "yellow", .domain_vendor = GetParam()};
    yellow_ = transport::Participant::create(c);
    link_ = std::make_unique<service::SharedParametersLink>(
        *yellow_, scene().game, id("yellow"), scene().game.parameter_values(),
        service::SharedParametersLinkOptions{.publish_own = false,
                                             .read_own = false,
                                             .validity = 2000ms,
                                             .period = 500ms,
                                             .bounds = {}},
        *log_);
  }

  // Runs the sender with `args` for `seconds` while yellow's link polls (when
  // yellow was started).
  Sent send(const std::string& args, double seconds = 3.0) {
    const fs::path out = fleets().root / ("sender-" + std::to_string(++runs_) + ".txt");
    const std::string cmd = std::string(V2V_SENDER) + " --vendor " + vendor() + " " + args +
                            " --seconds " + std::to_string(seconds) + " >" + out.string() +
                            " 2>/dev/null";
    Sent r;
    std::thread t([&] { r.code = WEXITSTATUS(std::system(cmd.c_str())); });
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds + 1);
    while (std::chrono::steady_clock::now() < until) {
      if (link_) link_->poll(now_ns());
      std::this_thread::sleep_for(20ms);
    }
    t.join();
    if (link_) link_->poll(now_ns());
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    r.out = text.str();
    return r;
  }
  static std::string identity(const fs::path& fleet, const std::string& name) {
    return "--fleet " + fleet.string() + " --identity " + name;
  }
  std::uint64_t accepted() const { return link_->table().counters().accepted; }

  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<transport::Participant> yellow_;
  std::unique_ptr<service::SharedParametersLink> link_;
  int runs_ = 0;
};

TEST_P(V2vSecurity, AValidFleetIdentityExchangesParameters) {
  start_yellow();
  const Sent s = send(identity(fleets().fleet, "red"), 4.0);
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_GE(accepted(), 1u) << s.out;
  EXPECT_EQ(link_->table().counters().rejected_total(), 0u);
  EXPECT_TRUE(link_->table().valid(id("red"), now_ns()));
  EXPECT_EQ(s.count("matched"), 1) << s.out;
  EXPECT_EQ(yellow_->security_status().unauthorized + s.count("unauthorized"), 0) << s.out;
  if (GetParam() == transport::Vendor::FastDds) {
    EXPECT_GE(yellow_->security_status().authorized, 1);  // Fast DDS reports it
  }
}

TEST_P(V2vSecurity, AParticipantWithoutSecurityGetsNothingAccepted) {
  start_yellow();
  const Sent s = send("--plain");
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_EQ(accepted(), 0u);
  EXPECT_EQ(s.count("matched"), 0) << s.out;  // the protected topic never matches it
  EXPECT_GT(s.count("sent"), 10) << s.out;
}

TEST_P(V2vSecurity, AnIdentityOfAnotherCaGetsNothingAcceptedAndIsReported) {
  start_yellow();
  const Sent s = send(identity(fleets().other, "red"), 4.0);
  ASSERT_EQ(s.code, 0) << s.out;  // valid in its own fleet
  EXPECT_EQ(accepted(), 0u);
  EXPECT_EQ(s.count("matched"), 0) << s.out;
  const transport::SecurityStatus y = yellow_->security_status();
  if (GetParam() == transport::Vendor::FastDds) {
    // Fast DDS reports the failed authentication on the side that ran the handshake.
    EXPECT_GE(y.unauthorized + s.count("unauthorized"), 1) << s.out;
  } else {
    // Cyclone only logs it; the transport turns the line into a SecurityError.
    EXPECT_GE(y.errors + s.count("errors"), 1) << s.out;
    if (y.errors > 0) {
      EXPECT_NE(y.last_error.find("ertificate"), std::string::npos) << y.last_error;
    }
  }
}

TEST_P(V2vSecurity, PermissionsSignedByAnotherCaAreRefusedAtCreation) {
  const Sent s = send(identity(fleets().mixed, "red"), 0.5);
  EXPECT_EQ(s.code, 3) << s.out;
  EXPECT_NE(s.out.find("DDS Security as 'red'"), std::string::npos) << s.out;
}

TEST_P(V2vSecurity, AnIdentityWithoutPublishPermissionCannotWriteAParameterTopic) {
  start_yellow();
  for (const char* who : {"monitor", "yellow"}) {  // an observer; another car
    const Sent s = send(identity(fleets().fleet, who), 0.5);
    EXPECT_EQ(s.code, 4) << who << ": " << s.out;
    EXPECT_NE(s.out.find("writer refused"), std::string::npos) << s.out;
  }
  EXPECT_EQ(accepted(), 0u);
}

TEST_P(V2vSecurity, AnExpiredCertificateIsRefused) {
  const Sent s = send(identity(fleets().fleet, "old"), 0.5);
  EXPECT_EQ(s.code, 3) << s.out;
}

TEST_P(V2vSecurity, AValueNamingAnotherCarThanTheSendersIdentityIsRefusedAndCounted) {
  start_yellow();
  // Red's identity may write only red's topic; a value there naming yellow is
  // not red's to send.
  const Sent s =
      send(identity(fleets().fleet, "red") + " --vehicle-id " + std::to_string(id("yellow")), 4.0);
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_EQ(accepted(), 0u);
  EXPECT_GE(link_->table().counters().rejected_for(sharing::Rejection::WrongSender), 1u);
}

TEST(V2vSecurityPolicy, AParticipantOfTheOtherVendorIsRefusedOnTheSecureDomain) {
  transport::ParticipantConfig c;
  c.vendor = transport::Vendor::FastDds;
  c.security = transport::SecurityConfig{.fleet = fleets().fleet.string(),
                                         .identity = "red",
                                         .domain_vendor = transport::Vendor::CycloneDds};
  try {
    transport::Participant::create(c);
    ADD_FAILURE() << "created";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the secure domain runs cyclonedds only"),
              std::string::npos)
        << e.what();
  }
  c.security->identity = "nobody";
  c.vendor = transport::Vendor::CycloneDds;
  try {
    transport::Participant::create(c);
    ADD_FAILURE() << "created";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist (make the fleet"), std::string::npos)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Vendors, V2vSecurity,
                         ::testing::Values(transport::Vendor::CycloneDds,
                                           transport::Vendor::FastDds),
                         [](const auto& vendor) {
                           return std::string(transport::to_string(vendor.param));
                         });

}  // namespace
