#pragma once
// The ping role, the process a person starts: runs every case for --rounds
// interleaved rounds, each against a fresh pong process, then reports.
#include "bench_options.hpp"
#include "latency_case.hpp"

#include <cstddef>

namespace gpgstack::transport::bench {

/// Runs the benchmark with the pings that `make` makes, for the message the
/// report describes as `message` (`serialized_bytes` on the wire). Exit code: 0
/// when no round trip of any case was lost and every case ran, else 1. Throws
/// std::invalid_argument for a bad --qos or --only.
int run_ping(const Options& o, const char* message, std::size_t serialized_bytes,
             const PingFactory& make);

}  // namespace gpgstack::transport::bench
