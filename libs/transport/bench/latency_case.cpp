#include "latency_case.hpp"

#include "bench_clock.hpp"
#include "bench_messages.hpp"
#include "bench_qos.hpp"
#include "child_process.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

namespace gpgstack::transport::bench {

using namespace std::chrono_literals;

Round run_case(const Pair& pair, Api api, int round, const Options& o, const PingFactory& make) {
  Round out;
  std::string prefix = std::string("gpgstack_bench/latency/r") + std::to_string(round) + "/" +
                       pair.tag + "_" + to_string(api);
  std::replace(prefix.begin(), prefix.end(), '-', '_');
  const Topics topics(prefix);
  const Setup s{o.domain, bench_qos(o.qos), topics.ping, topics.pong,
                std::string("bench-ping-") + gt::to_string(pair.ping) + "-" + to_string(api)};
  const auto case_deadline = Clock::now() + std::chrono::seconds(o.case_timeout_s);

  std::vector<std::string> args = {"transport_latency_bench",
                                   "--pong",
                                   gt::to_string(pair.pong),
                                   to_string(api),
                                   "--message",
                                   o.message,
                                   "--qos",
                                   o.qos,
                                   "--domain",
                                   std::to_string(o.domain),
                                   "--topic-prefix",
                                   prefix,
                                   "--parent-pid",
                                   std::to_string(getpid()),
                                   "--child-timeout",
                                   std::to_string(o.case_timeout_s + 30)};
  if (o.verbose) args.push_back("--verbose");

  EchoWaiter waiter;
  std::unique_ptr<PingSide> ping;
  std::optional<ChildProcess> pong;
  try {
    pong.emplace(args);
    ping = make(pair.ping, api, s, waiter);
  } catch (const std::exception& e) {
    out.failure = e.what();
    return out;
  }
  auto fail = [&](std::string why) {
    if (std::string ended = pong->exited(); !ended.empty()) why += " (the pong " + ended + ")";
    out.failure = std::move(why);
  };

  // 1. Discovery, both directions.
  const auto match_deadline =
      std::min(case_deadline, Clock::now() + std::chrono::seconds(o.match_timeout_s));
  while (!ping->matched()) {
    if (!pong->exited().empty() || Clock::now() > match_deadline) {
      fail("no match within " + std::to_string(o.match_timeout_s) + " s");
      return out;
    }
    std::this_thread::sleep_for(2ms);
  }
  // 2. Probe until an echo comes back: both sides have matched each other (a
  // volatile sample written before the remote reader matched may be dropped).
  std::uint64_t seq = 0;
  for (;;) {
    waiter.arm(++seq);
    if (!ping->send(seq)) {
      fail(ping->error());
      return out;
    }
    if (waiter.wait(100ms)) break;
    if (!pong->exited().empty() || Clock::now() > match_deadline) {
      fail("no echo within " + std::to_string(o.match_timeout_s) + " s of starting");
      return out;
    }
  }
  std::this_thread::sleep_for(10ms);  // late echoes of earlier probes are not counted
  waiter.take_stray();

  // 3. Warm-up, then the measured round trips.
  const auto rtt_timeout = std::chrono::milliseconds(o.rtt_timeout_ms);
  out.rtt_us.reserve(static_cast<std::size_t>(o.count));
  for (int i = 0; i < o.warmup + o.count; ++i) {
    if (Clock::now() > case_deadline) {
      fail("case not done within " + std::to_string(o.case_timeout_s) + " s");
      break;
    }
    waiter.arm(++seq);
    const Clock::time_point t0 = Clock::now();
    if (!ping->send(seq)) {
      fail(ping->error());
      break;
    }
    const std::optional<Clock::time_point> t1 = waiter.wait(rtt_timeout);
    if (!t1) {
      ++out.lost;
      continue;
    }
    if (i >= o.warmup)
      out.rtt_us.push_back(std::chrono::duration<double, std::micro>(*t1 - t0).count());
  }
  out.late = waiter.take_stray();

  // 4. Stop the pong, then the ping.
  if (std::string ended = pong->stop(); !ended.empty() && out.failure.empty())
    out.failure = "the pong " + ended;
  ping.reset();
  return out;
}

}  // namespace gpgstack::transport::bench
