#pragma once
// How long before its deadline a plan must be handed to DDS: the configured
// margin, or twice the slowest of the last kWindow publishes if that is longer,
// at most a quarter of the deadline. A window and a cap rather than a running
// maximum: a single write that blocked (a Fast DDS reliable write may block for up
// to 100 ms) must not shorten every later solve. A 1-hour soak showed what a
// running maximum does: one 101 ms write, and every cycle after it missed its
// deadline.
#include <array>
#include <chrono>
#include <cstddef>

namespace gpgstack::planner {

class PublishMargin {
 public:
  static constexpr std::size_t kWindow = 32;

  PublishMargin(std::chrono::nanoseconds configured, std::chrono::nanoseconds deadline)
      : configured_(configured), cap_(deadline / 4) {}

  /// One publish took `took` (the DDS write).
  void observe(std::chrono::nanoseconds took) {
    recent_[next_] = took;
    next_ = (next_ + 1) % kWindow;
  }

  std::chrono::nanoseconds margin() const {
    std::chrono::nanoseconds slowest{0};
    for (const std::chrono::nanoseconds t : recent_) slowest = std::max(slowest, t);
    return std::max(configured_, std::min(2 * slowest, cap_));
  }

 private:
  std::chrono::nanoseconds configured_, cap_;
  std::array<std::chrono::nanoseconds, kWindow> recent_{};
  std::size_t next_ = 0;
};

}  // namespace gpgstack::planner
