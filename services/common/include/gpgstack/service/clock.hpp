#pragma once
// The two clocks of a service, injected so that tests can drive time:
// - steady time (std::chrono::steady_clock) for every deadline and duration inside
//   one process: it never jumps;
// - the stamp clock (CLOCK_REALTIME, ns since the Unix epoch) for the stamps that
//   messages carry: processes of one host share it, so a stamp made by perception
//   can be compared with the planner's clock. Across hosts it needs PTP or NTP
//   synchronisation; latencies between hosts are then only as good as that.
#include <chrono>
#include <cstdint>

namespace gpgstack::service {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::chrono::steady_clock::time_point steady_now() const = 0;
  /// ns since the Unix epoch.
  virtual std::int64_t stamp_now_ns() const = 0;
};

/// The process's real clocks.
class SystemClock final : public Clock {
 public:
  std::chrono::steady_clock::time_point steady_now() const override {
    return std::chrono::steady_clock::now();
  }
  std::int64_t stamp_now_ns() const override;
  static const SystemClock& instance();
};

}  // namespace gpgstack::service
