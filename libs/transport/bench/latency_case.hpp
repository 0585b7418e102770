#pragma once
// One case in one round: start the pong, make the ping, wait for the match and
// the first echo, warm up, then time --count round trips.
#include "bench_api.hpp"
#include "bench_options.hpp"
#include "echo_waiter.hpp"
#include "ping_pong_sides.hpp"
#include "vendor_pairs.hpp"

#include "gpgstack/transport/vendor.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gpgstack::transport::bench {

/// make_ping<T> (ping_pong_factory.hpp) bound to the message of the run.
using PingFactory = std::function<std::unique_ptr<PingSide>(gt::Vendor vendor, Api api,
                                                            const Setup& s, EchoWaiter& waiter)>;

/// What one case gathered in one round.
struct Round {
  std::vector<double> rtt_us;
  std::int64_t lost = 0;
  std::int64_t late = 0;
  std::string failure;
};

Round run_case(const Pair& pair, Api api, int round, const Options& o, const PingFactory& make);

}  // namespace gpgstack::transport::bench
