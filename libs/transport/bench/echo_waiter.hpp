#pragma once
// The ping's rendezvous with its listener. The listener thread stamps the time
// an echo arrives, so that a round trip ends when the ping's listener has the
// echo, not when the waiting ping thread wakes up.
#include "bench_clock.hpp"

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

namespace gpgstack::transport::bench {

class EchoWaiter {
 public:
  void arm(std::uint64_t seq);
  /// Called by the ping's listener thread for every echo.
  void on_echo(std::uint64_t seq);
  /// When the echo of the armed sequence number arrived; nullopt on timeout.
  std::optional<Clock::time_point> wait(Clock::duration timeout);
  /// Echoes of sequence numbers not (or no longer) awaited: late ones.
  std::int64_t take_stray();

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t expected_ = 0;
  bool arrived_ = false;
  Clock::time_point at_{};
  std::int64_t stray_ = 0;
};

}  // namespace gpgstack::transport::bench
