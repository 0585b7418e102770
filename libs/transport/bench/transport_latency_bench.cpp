// Round-trip latency of gpgstack's transport against the vendors' own APIs.
//
// A ping writes a message, a pong in another process echoes it from its
// data-available listener, and the ping's listener takes the echo; the ping
// thread waits for it on a condition variable. The round trip is timed with
// steady_clock from just before the write to the moment the ping's listener has
// the echo. Each case is one (ping vendor, pong vendor, API) combination:
//
//   ours  Participant::create / create_publisher<T> / create_subscriber<T> with
//         SubscriberOptions::on_message (conversion and validation included)
//   raw   the vendor's API with the same generated types and the same QoS:
//         Fast DDS DataWriter / DataReaderListener + take_next_sample;
//         Cyclone dds_create_* + dds_lset_data_available + dds_take with loans
//
// Per case: a probe until the first echo arrives, a warm-up, then --count measured
// round trips; all cases are repeated for --rounds interleaved rounds, so that the
// machine's noise hits every case alike. The pong of every case is a fresh child
// process (this executable with --pong), stopped and reaped when the case ends.
//
// Raw participants are loopback-only exactly like ours: the Fast DDS participant
// QoS, the writer and reader QoS and the Cyclone domain XML are made by the
// transport's own (private) functions, so ours and raw also share every QoS value.
//
// Exits non-zero when any round trip of any case is lost or a case fails to set up.
// DDS traffic must never leave the machine: this refuses to start outside a
// private network namespace (tests/netns/run-in-private-netns.sh).
//
// This file wires the parts together; each lives in its own file here:
//   bench_command_line / bench_options   the command line and what it sets
//   ping_process / latency_case          the ping role: rounds, cases, round trips
//   pong_process / child_process         the pong role and its child process
//   ping_pong_factory                    ours, raw Fast DDS or raw Cyclone DDS
//   latency_stats / latency_report       the statistics, the table and the CSV
#include "bench_command_line.hpp"
#include "bench_messages.hpp"
#include "bench_options.hpp"
#include "gpgstack/transport/private_network_namespace.hpp"
#include "ping_pong_factory.hpp"
#include "ping_process.hpp"
#include "pong_process.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

namespace gpgstack::transport::bench {
namespace {

/// The role this process was started for, with the message type of the run: the
/// pings and pongs are made for T here, the roles themselves know no message type.
template <class T>
int run(const Options& o) {
  if (!o.pong.empty()) return run_pong(o, &make_pong<T>);
  const T message = BenchMessage<T>::make();
  return run_ping(o, BenchMessage<T>::describe(), serialized_size(message),
                  [&message](gt::Vendor vendor, Api api, const Setup& s, EchoWaiter& waiter) {
                    return make_ping<T>(vendor, api, s, waiter, message);
                  });
}

}  // namespace
}  // namespace gpgstack::transport::bench

int main(int argc, char** argv) {
  namespace bench = gpgstack::transport::bench;
  namespace gm = gpgstack::messages;
  CLI::App app;
  bench::Options o;
  bench::configure_command_line(app, o);
  CLI11_PARSE(app, argc, argv);

  if (!gpgstack::transport::in_private_network_namespace()) {
    std::fprintf(stderr,
                 "transport_latency_bench starts DDS participants and must run inside a private "
                 "network namespace whose only interface is lo, so that no DDS traffic can leave "
                 "the machine. Run it through tests/netns/run-in-private-netns.sh, e.g.\n"
                 "  tests/netns/run-in-private-netns.sh <build>/libs/transport/bench/"
                 "transport_latency_bench\n");
    return 2;
  }
  if (!o.verbose) spdlog::set_level(spdlog::level::warn);
  try {
    return o.message == "plan" ? bench::run<gm::Plan>(o) : bench::run<gm::WorldState>(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "transport_latency_bench: %s\n", e.what());
    return 2;
  }
}
