#pragma once
// How often a repeated refusal is logged. A peer that floods a topic with bad
// samples must not flood the log (and the disk) with one line each: the first few
// are logged, then every 100th, each line with the count so far; the counter
// itself (in telemetry) counts every one.
#include <cstdint>

namespace gpgstack::service {

/// True for the `count`-th refusal (1-based) that is worth a log line.
constexpr bool worth_logging(std::uint64_t count) { return count <= 5 || count % 100 == 0; }

}  // namespace gpgstack::service
