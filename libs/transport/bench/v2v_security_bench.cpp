// The cost of DDS Security on the shared-parameters topics: round trips of a
// vehicle's parameters between two cars, secure (config/dds/secure-vehicle.yaml's
// settings with a fleet of deploy/make-fleet-pki.sh) against plain, per vendor,
// and the time until the two cars have matched.
//
// Red (the ping, this process) writes its parameters on gpgstack/vehicle_parameters/red;
// yellow (the pong, a fresh child process per case: this executable with --pong)
// echoes each on gpgstack/vehicle_parameters/yellow from its data callback. The
// match time runs from the creation of red's participant, with yellow's ready,
// until the first echo of a probe written every 10 ms: discovery, and with
// security the authentication handshake, the key exchange and the secure endpoint
// discovery. Then a warm-up and --count round trips with one outstanding, timed
// with steady_clock. Cases are repeated for --rounds interleaved rounds.
//
//   deploy/bench-v2v-security.sh [--count N] [--rounds R]   (makes the fleet, runs this)
//
// Starts DDS participants: refuses to run outside a private network namespace.
#include "child_process.hpp"
#include "latency_stats.hpp"

#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/private_network_namespace.hpp"
#include "gpgstack/transport/qos.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

using namespace gpgstack;
namespace gt = gpgstack::transport;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::string fleet;
  int count = 500, rounds = 3, warmup = 20;
  int match_timeout_s = 20;
  // --pong (internal)
  bool pong = false;
  std::string vendor = "cyclonedds";
  bool secure = false;
  int seconds = 60;
};

gt::ParticipantConfig config(gt::Vendor vendor, bool secure, const std::string& fleet,
                             const std::string& identity) {
  gt::ParticipantConfig c;
  c.vendor = vendor;
  c.name = "v2v-bench-" + identity;
  if (secure)
    c.security = gt::SecurityConfig{.fleet = fleet, .identity = identity, .domain_vendor = vendor};
  return c;
}

std::string topic(const char* car) { return std::string("gpgstack/vehicle_parameters/") + car; }

// Yellow: echoes every value of red's topic on its own, until killed or --seconds.
int run_pong(const Options& o) {
  auto p = gt::Participant::create(config(gt::parse_vendor(o.vendor), o.secure, o.fleet, "yellow"));
  auto echo = p->create_publisher<messages::VehicleParameters>(
      topic("yellow"), gt::qos_profile("vehicle_parameters"));
  gt::SubscriberOptions<messages::VehicleParameters> so;
  so.on_message = [&echo](const messages::VehicleParameters& m) { (void)echo.write(m); };
  auto in = p->create_subscriber<messages::VehicleParameters>(
      topic("red"), gt::qos_profile("vehicle_parameters"), std::move(so));
  const auto until = Clock::now() + std::chrono::seconds(o.seconds);
  while (Clock::now() < until && getppid() != 1)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}

struct CaseResult {
  std::vector<double> rtt_us;
  std::vector<double> match_ms;
  std::int64_t lost = 0;
  std::vector<std::string> failures;
};

// One round of one case.
void run_case(const char* self, gt::Vendor vendor, bool secure, const Options& o, CaseResult& r) {
  std::vector<std::string> args{
      self,      "--pong", "--vendor",       gt::to_string(vendor),
      "--fleet", o.fleet,  "--pong-seconds", std::to_string(o.match_timeout_s + 120)};
  if (secure) args.push_back("--secure");
  transport::bench::ChildProcess pong(args);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its endpoints are made

  std::mutex m;
  std::condition_variable cv;
  std::uint64_t echoed = 0;  // version of the last echo
  const auto t0 = Clock::now();
  auto p = gt::Participant::create(config(vendor, secure, o.fleet, "red"));
  auto out = p->create_publisher<messages::VehicleParameters>(
      topic("red"), gt::qos_profile("vehicle_parameters"));
  gt::SubscriberOptions<messages::VehicleParameters> so;
  so.on_message = [&](const messages::VehicleParameters& e) {
    {
      std::lock_guard lock(m);
      echoed = std::max(echoed, e.version);
    }
    cv.notify_all();
  };
  auto in = p->create_subscriber<messages::VehicleParameters>(
      topic("yellow"), gt::qos_profile("vehicle_parameters"), std::move(so));
  messages::VehicleParameters msg = messages::samples::vehicle_parameters(1);
  msg.version = 0;
  auto round_trip = [&](std::chrono::milliseconds timeout) -> std::optional<double> {
    ++msg.version;
    const auto start = Clock::now();
    (void)out.write(msg);
    std::unique_lock lock(m);
    if (!cv.wait_for(lock, timeout, [&] { return echoed >= msg.version; })) return std::nullopt;
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  };
  // Probes until the first echo: the match time.
  bool matched = false;
  while (Clock::now() - t0 < std::chrono::seconds(o.match_timeout_s)) {
    if (round_trip(std::chrono::milliseconds(10))) {
      matched = true;
      break;
    }
  }
  if (!matched) {
    r.failures.push_back("no echo within " + std::to_string(o.match_timeout_s) + " s");
    return;
  }
  r.match_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  for (int i = 0; i < o.warmup; ++i)
    if (!round_trip(std::chrono::milliseconds(1000))) ++r.lost;
  for (int i = 0; i < o.count; ++i) {
    if (const auto us = round_trip(std::chrono::milliseconds(1000)))
      r.rtt_us.push_back(*us);
    else
      ++r.lost;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"v2v_security_bench: round trips of shared parameters, secure vs plain"};
  Options o;
  app.add_option("--fleet", o.fleet, "a fleet of deploy/make-fleet-pki.sh with red and yellow")
      ->required();
  app.add_option("--count", o.count, "measured round trips per case and round")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--rounds", o.rounds)->check(CLI::Range(1, 100));
  app.add_option("--warmup", o.warmup)->check(CLI::Range(0, 100000));
  app.add_option("--match-timeout-s", o.match_timeout_s)->check(CLI::Range(1, 600));
  app.add_flag("--pong", o.pong)->group("");
  app.add_option("--vendor", o.vendor)->group("");
  app.add_flag("--secure", o.secure)->group("");
  app.add_option("--pong-seconds", o.seconds)->group("");
  CLI11_PARSE(app, argc, argv);
  if (!gt::in_private_network_namespace()) {
    std::fprintf(stderr,
                 "v2v_security_bench starts DDS participants: run it inside a private network "
                 "namespace (deploy/bench-v2v-security.sh does)\n");
    return 2;
  }
  spdlog::set_level(spdlog::level::warn);
  try {
    if (o.pong) return run_pong(o);
    struct Case {
      gt::Vendor vendor;
      bool secure;
      CaseResult result;
    };
    std::vector<Case> cases;
    for (gt::Vendor v : {gt::Vendor::CycloneDds, gt::Vendor::FastDds})
      for (bool secure : {false, true}) cases.push_back({v, secure, {}});
    for (int round = 0; round < o.rounds; ++round) {
      std::vector<Case*> order;
      for (Case& c : cases) order.push_back(&c);
      if (round % 2 == 1) std::reverse(order.begin(), order.end());
      for (Case* c : order) {
        std::fprintf(stderr, "round %d/%d: %-10s %-6s ... ", round + 1, o.rounds,
                     gt::to_string(c->vendor), c->secure ? "secure" : "plain");
        const std::size_t before = c->result.rtt_us.size();
        run_case(argv[0], c->vendor, c->secure, o, c->result);
        std::fprintf(stderr, "%zu round trips, match %.0f ms\n", c->result.rtt_us.size() - before,
                     c->result.match_ms.empty() ? NAN : c->result.match_ms.back());
      }
    }
    std::printf(
        "\nShared parameters between two cars (VehicleParameters, %zu B of cost weights), "
        "round trip with one outstanding, %d round(s) of %d, loopback, one private network "
        "namespace\n",
        messages::samples::vehicle_parameters(1).cost_weights.size() * sizeof(double), o.rounds,
        o.count);
    std::printf("%-10s %-7s | %11s %11s %9s | %12s %12s | %5s\n", "vendor", "profile", "RTT median",
                "RTT p99", "RTT max", "match median", "match max", "lost");
    std::printf("%-10s %-7s | %11s %11s %9s | %12s %12s | %5s\n", "", "", "[us]", "[us]", "[us]",
                "[ms]", "[ms]", "");
    bool ok = true;
    for (Case& c : cases) {
      const auto s = transport::bench::stats(c.result.rtt_us);
      const auto mt = transport::bench::stats(c.result.match_ms);
      std::printf("%-10s %-7s | %11.1f %11.1f %9.1f | %12.1f %12.1f | %5lld\n",
                  gt::to_string(c.vendor), c.secure ? "secure" : "plain", s.median, s.p99, s.max,
                  mt.median, mt.max, static_cast<long long>(c.result.lost));
      for (const std::string& f : c.result.failures) {
        std::printf("  %s %s: %s\n", gt::to_string(c.vendor), c.secure ? "secure" : "plain",
                    f.c_str());
        ok = false;
      }
      ok = ok && c.result.lost == 0;
    }
    // The cases go plain, secure for each vendor (as made above).
    for (std::size_t i = 0; i + 1 < cases.size(); i += 2) {
      const auto plain = transport::bench::stats(cases[i].result.rtt_us);
      const auto secure = transport::bench::stats(cases[i + 1].result.rtt_us);
      std::printf("%s: secure / plain RTT median %.2f, p99 %.2f\n", gt::to_string(cases[i].vendor),
                  secure.median / plain.median, secure.p99 / plain.p99);
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "v2v_security_bench: %s\n", e.what());
    return 2;
  }
}
