#pragma once
// How often a repeated refusal is logged, by the transport (a sample rejected at
// the edge) and by the services (a message refused for what it says). A peer that
// floods a topic with bad samples must not flood the log (and the disk) with one
// line each: the first few are logged, then every 100th, each line with the count
// so far; the counter itself (in telemetry) counts every one.
#include <cstdint>

namespace gpgstack::transport {

/// True for the `count`-th refusal (1-based) that is worth a log line.
constexpr bool worth_logging(std::uint64_t count) { return count <= 5 || count % 100 == 0; }

}  // namespace gpgstack::transport
