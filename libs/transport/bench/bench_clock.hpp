#pragma once
// The one clock of the benchmark: round trips, deadlines and timeouts are all
// measured with steady_clock, which adjustments of the wall clock cannot move.
#include <chrono>

namespace gpgstack::transport::bench {

using Clock = std::chrono::steady_clock;

}  // namespace gpgstack::transport::bench
