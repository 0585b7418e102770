#include "bench_command_line.hpp"

namespace gpgstack::transport::bench {

void configure_command_line(CLI::App& app, Options& o) {
  app.description(
      "Round-trip latency of gpgstack's transport (ours) against the vendors' raw APIs, for\n"
      "Fast<->Fast, Cyclone<->Cyclone, Fast ping<->Cyclone pong and Cyclone ping<->Fast pong.\n"
      "Run it only inside a private network namespace: tests/netns/run-in-private-netns.sh");
  app.add_option("--count", o.count, "measured round trips per case and round")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--rounds", o.rounds, "interleaved rounds of all cases")
      ->check(CLI::Range(1, 1000));
  app.add_option("--warmup", o.warmup, "unmeasured round trips before each case")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--message", o.message, "plan or world_state")
      ->check(CLI::IsMember({"plan", "world_state"}));
  app.add_option("--qos", o.qos,
                 "bench (reliable, volatile, keep-last 10) or a transport profile name");
  app.add_option("--csv", o.csv, "also write the results to this CSV file");
  app.add_option("--only", o.only,
                 "pairs to run: fast-fast, cyclone-cyclone, fast-cyclone, cyclone-fast")
      ->check(CLI::IsMember({"fast-fast", "cyclone-cyclone", "fast-cyclone", "cyclone-fast"}));
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--rtt-timeout-ms", o.rtt_timeout_ms,
                 "a round trip without echo after this is lost")
      ->check(CLI::Range(1, 60000));
  app.add_option("--match-timeout", o.match_timeout_s, "seconds for discovery and the first echo")
      ->check(CLI::Range(1, 600));
  app.add_option("--case-timeout", o.case_timeout_s, "seconds one case may take in all")
      ->check(CLI::Range(1, 3600));
  app.add_flag("--verbose", o.verbose, "keep the transport's info log");
  // The pong role, started by the ping for each case.
  app.add_option("--pong", o.pong, "internal: run as the pong: <vendor> <ours|raw>")
      ->expected(2)
      ->group("");
  app.add_option("--topic-prefix", o.topic_prefix)->group("");
  app.add_option("--parent-pid", o.parent_pid)->group("");
  app.add_option("--child-timeout", o.child_timeout_s)->group("");
}

}  // namespace gpgstack::transport::bench
