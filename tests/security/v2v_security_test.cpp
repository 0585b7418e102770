// DDS Security on the shared-parameters topics, per vendor: a car with a valid
// fleet identity exchanges its parameters; a participant without security, with
// an identity of another CA, with permissions signed by another CA, without
// publish permission or with an expired certificate gets nothing accepted, and
// the counters or errors that show it are checked. Also a value naming another
// car than the identity that may write its topic (item 3 of issue 12 with security on).
// And every other topic (issue 24): nothing from an unauthenticated participant is
// accepted on plans or world states, only perception may write world states and
// only a car its own plans and estimates (a car's identity, even compromised,
// cannot write another car's), and an estimate (which may hold a copy of a shared
// value) is never on the wire in plaintext, where a plan (signed, not encrypted) is.
//
// The fleets are made by deploy/make-fleet-pki.sh in a temporary folder; every
// participant runs in this process, inside the test's private network namespace.
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/shared_parameters_link.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/private_network_namespace.hpp"
#include "gpgstack/transport/qos.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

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

// Three fleets: the fleet (red, yellow, the observers monitor and perception, and
// an expired identity old), another fleet with its own CA (red), and a fleet folder whose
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
    run(script + " --out " + x.fleet.string() +
        " --vehicles red,yellow --observers monitor,perception");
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

namespace {

// Every frame on lo while it runs, read from an AF_PACKET socket (this test's
// network namespace: the root of its user namespace may open one).
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) {
      error_ = std::string("AF_PACKET socket: ") + std::strerror(errno);
      return;
    }
    sockaddr_ll at{};
    at.sll_family = AF_PACKET;
    at.sll_protocol = htons(ETH_P_ALL);
    at.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    timeval timeout{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) {
      error_ = std::string("bind to lo: ") + std::strerror(errno);
      return;
    }
    reader_ = std::thread([this] {
      std::vector<unsigned char> frame(65536);
      while (!stop_) {
        const ssize_t n = ::recv(fd_, frame.data(), frame.size(), 0);
        if (n <= 0) continue;
        std::lock_guard lock(mutex_);
        if (bytes_.size() < (64u << 20))
          bytes_.insert(bytes_.end(), frame.begin(), frame.begin() + n);
        ++frames_;
      }
    });
  }
  ~LoopbackCapture() {
    stop_ = true;
    if (reader_.joinable()) reader_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  const std::string& error() const { return error_; }
  std::size_t frames() {
    std::lock_guard lock(mutex_);
    return frames_;
  }
  /// How often the 8 bytes of `value` (little-endian, as CDR sends it here) appear.
  int occurrences(double value) {
    unsigned char needle[8];
    std::memcpy(needle, &value, 8);
    std::lock_guard lock(mutex_);
    int n = 0;
    for (auto it = bytes_.begin();
         (it = std::search(it, bytes_.end(), needle, needle + 8)) != bytes_.end(); ++it)
      ++n;
    return n;
  }

 private:
  int fd_ = -1;
  std::string error_;
  std::atomic<bool> stop_{false};
  std::thread reader_;
  std::mutex mutex_;
  std::vector<unsigned char> bytes_;
  std::size_t frames_ = 0;
};

}  // namespace

// A secure reader of every topic but the parameters', in this process, as the
// perception, planner and telemetry processes read them: world states, and the
// plans and estimates of red and of yellow (each car's on its own topic).
class SecureTopics : public V2vSecurity {
 protected:
  void start_reader() {
    transport::ParticipantConfig c;
    c.vendor = GetParam();
    c.name = "v2v-reader";
    c.security = transport::SecurityConfig{
        .fleet = fleets().fleet.string(), .identity = "yellow", .domain_vendor = GetParam()};
    reader_ = transport::Participant::create(c);
    for (const char* car : {"red", "yellow"}) {
      plans_.push_back(reader_->create_subscriber<messages::Plan>(
          transport::car_topic<messages::Plan>(car), transport::qos_profile("plan")));
      estimates_.push_back(reader_->create_subscriber<messages::ParameterEstimates>(
          transport::car_topic<messages::ParameterEstimates>(car),
          transport::qos_profile("estimates")));
    }
    states_.emplace(reader_->create_subscriber<messages::WorldState>(
        transport::MessageTraits<messages::WorldState>::default_topic,
        transport::qos_profile("state")));
  }
  /// What arrived of `kind` ("plan", "estimates" or "world_state"; plans and
  /// estimates on `car`'s topic).
  std::int64_t received(const char* kind, const char* car = "red") {
    // Drained: the queues are keep-last; the counters count every delivery.
    for (auto& r : plans_)
      while (r.take()) {
      }
    for (auto& r : estimates_)
      while (r.take()) {
      }
    while (states_->take()) {
    }
    const std::string k = kind;
    const std::size_t i = std::string(car) == "red" ? 0 : 1;
    if (k == "plan") return plans_[i].status().received;
    if (k == "world_state") return states_->status().received;
    return estimates_[i].status().received;
  }
  std::unique_ptr<transport::Participant> reader_;
  std::vector<transport::Subscriber<messages::Plan>> plans_;                    // red's, yellow's
  std::vector<transport::Subscriber<messages::ParameterEstimates>> estimates_;  // the same
  std::optional<transport::Subscriber<messages::WorldState>> states_;
};

TEST_P(SecureTopics, NothingFromAParticipantWithoutAnIdentityIsAcceptedOnPlansOrWorldStates) {
  // Before, under --secure a participant with no identity at all drove the car
  // with forged plans (Cyclone let it reach the unprotected topics).
  start_reader();
  for (const char* kind : {"plan", "world_state"}) {
    const std::int64_t before = received(kind);
    const Sent s = send(std::string("--plain --kind ") + kind, 3.0);
    ASSERT_EQ(s.code, 0) << kind << ": " << s.out;
    EXPECT_GT(s.count("sent"), 10) << s.out;
    EXPECT_EQ(s.count("matched"), 0) << kind << ": " << s.out;
    EXPECT_EQ(received(kind) - before, 0) << kind << ": a plain participant's samples arrived";
  }
  // The control: the same from a car's identity arrives.
  const Sent s = send(identity(fleets().fleet, "red") + " --kind plan", 3.0);
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_GT(received("plan"), 0) << s.out;
}

TEST_P(SecureTopics, OnlyPerceptionWritesWorldStatesAndOnlyACarWritesPlans) {
  start_reader();
  const struct {
    const char* who;
    const char* kind;
  } refused[] = {{"monitor", "world_state"},
                 {"red", "world_state"},
                 {"monitor", "plan"},
                 {"perception", "plan"},
                 {"monitor", "estimates"}};
  for (const auto& r : refused) {
    const Sent s = send(identity(fleets().fleet, r.who) + " --kind " + r.kind, 0.5);
    EXPECT_EQ(s.code, 4) << r.who << " writing " << r.kind << ": " << s.out;
  }
  const Sent s = send(identity(fleets().fleet, "perception") + " --kind world_state", 3.0);
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_GT(received("world_state"), 0) << s.out;
}

TEST_P(SecureTopics, ACarsIdentityCannotWriteAnotherCarsPlansOrEstimates) {
  // Before, every car wrote one plan topic and one estimates topic: yellow's
  // identity (a compromised car) could publish plans and estimates in red's name,
  // and only the readers' first-writer pinning stood against it.
  start_reader();
  for (const char* kind : {"plan", "estimates"}) {
    const Sent s = send(identity(fleets().fleet, "yellow") + " --kind " + kind +
                            " --topic-of red --vehicle-id " + std::to_string(id("red")),
                        0.5);
    EXPECT_EQ(s.code, 4) << "yellow writing red's " << kind << ": " << s.out;
  }
  // The control: yellow's own plans and estimates, on its topics, arrive.
  for (const char* kind : {"plan", "estimates"}) {
    const std::int64_t before = received(kind, "yellow");
    const Sent s = send(identity(fleets().fleet, "yellow") + " --kind " + kind +
                            " --topic-of yellow --vehicle-id " + std::to_string(id("yellow")),
                        3.0);
    ASSERT_EQ(s.code, 0) << kind << ": " << s.out;
    EXPECT_GT(received(kind, "yellow") - before, 0) << kind << ": " << s.out;
  }
}

TEST_P(SecureTopics, AnEstimateIsNeverOnTheWireInPlaintextWhereAPlanIs) {
  // Before, red's encrypted shared weight went out in plaintext in the learner's
  // estimates (which start from an expired shared value).
  start_reader();
  const double plan_marker = 0.987654321098765, estimate_marker = 0.123456789012345;
  LoopbackCapture capture;
  ASSERT_EQ(capture.error(), "");
  const Sent p =
      send(identity(fleets().fleet, "red") + " --kind plan --marker 0.987654321098765", 3.0);
  const Sent e =
      send(identity(fleets().fleet, "red") + " --kind estimates --marker 0.123456789012345", 3.0);
  ASSERT_EQ(p.code, 0) << p.out;
  ASSERT_EQ(e.code, 0) << e.out;
  EXPECT_GT(received("plan"), 0) << p.out;
  EXPECT_GT(received("estimates"), 0) << e.out;  // delivered, and decrypted
  EXPECT_GT(capture.frames(), 100u);
  // Signed, not encrypted: the plan's input is on the wire (the capture sees payloads).
  EXPECT_GT(capture.occurrences(plan_marker), 10);
  EXPECT_EQ(capture.occurrences(estimate_marker), 0) << "an estimate's value went out in plaintext";
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecureTopics,
                         ::testing::Values(transport::Vendor::FastDds,
                                           transport::Vendor::CycloneDds),
                         [](const auto& vendor) {
                           return std::string(transport::to_string(vendor.param));
                         });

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
