#include "ping_process.hpp"

#include "bench_clock.hpp"
#include "bench_qos.hpp"
#include "case_result.hpp"
#include "latency_report.hpp"
#include "latency_stats.hpp"
#include "vendor_pairs.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gpgstack::transport::bench {

int run_ping(const Options& o, const char* message, std::size_t serialized_bytes,
             const PingFactory& make) {
  const gt::Qos qos = bench_qos(o.qos);
  if (std::string e = qos.check(); !e.empty()) throw std::invalid_argument(e);

  std::vector<const Pair*> pairs;
  for (const Pair& p : kPairs)
    if (o.only.empty() || std::find(o.only.begin(), o.only.end(), p.tag) != o.only.end())
      pairs.push_back(&p);
  if (pairs.empty()) throw std::invalid_argument("--only matches no pair");

  std::printf(
      "gpgstack transport latency: ping-pong round trips, ping and pong in separate processes\n");
  std::printf("  message : %s, %zu B serialized (CDR incl. encapsulation)\n", message,
              serialized_bytes);
  std::printf("  QoS     : %s (ours and raw alike)\n", describe(qos).c_str());
  std::printf(
      "  runs    : per case %d warm-up + %d measured round trips, %d interleaved round(s)\n",
      o.warmup, o.count, o.rounds);
  std::printf("  timeouts: %d ms per round trip, %d s to match, %d s per case\n\n",
              o.rtt_timeout_ms, o.match_timeout_s, o.case_timeout_s);

  // Cases in a fixed order, reversed every other round so that slow drifts of
  // the machine do not favour one side.
  std::vector<Case> cases;
  for (const Pair* p : pairs)
    for (Api api : {Api::Ours, Api::Raw}) cases.push_back({p, api, {}});
  const auto started = Clock::now();
  for (int round = 0; round < o.rounds; ++round) {
    std::vector<Case*> order;
    for (Case& c : cases) order.push_back(&c);
    if (round % 2 == 1) std::reverse(order.begin(), order.end());
    for (Case* c : order) {
      std::fprintf(stderr, "round %d/%d: %-20s %-4s ... ", round + 1, o.rounds, c->pair->tag,
                   to_string(c->api));
      Round r = run_case(*c->pair, c->api, round, o, make);
      const Stats st = stats(r.rtt_us);
      std::fprintf(stderr, "median %s us, %lld lost%s%s\n", num("%.1f", st.median).c_str(),
                   static_cast<long long>(r.lost),
                   r.failure.empty() ? "" : ", FAILED: ", r.failure.c_str());
      c->result.rounds.push_back(std::move(r.rtt_us));
      c->result.lost += r.lost;
      c->result.late += r.late;
      if (!r.failure.empty())
        c->result.failures.push_back("round " + std::to_string(round + 1) + ": " + r.failure);
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();

  return report_results(cases, o, elapsed) ? 0 : 1;
}

}  // namespace gpgstack::transport::bench
