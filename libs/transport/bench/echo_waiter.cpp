#include "echo_waiter.hpp"

#include <utility>

namespace gpgstack::transport::bench {

void EchoWaiter::arm(std::uint64_t seq) {
  std::lock_guard lock(mutex_);
  expected_ = seq;
  arrived_ = false;
}

void EchoWaiter::on_echo(std::uint64_t seq) {
  const Clock::time_point now = Clock::now();
  {
    std::lock_guard lock(mutex_);
    if (seq != expected_ || arrived_) {
      ++stray_;
      return;
    }
    arrived_ = true;
    at_ = now;
  }
  changed_.notify_one();
}

std::optional<Clock::time_point> EchoWaiter::wait(Clock::duration timeout) {
  std::unique_lock lock(mutex_);
  if (!changed_.wait_for(lock, timeout, [&] { return arrived_; })) return std::nullopt;
  return at_;
}

std::int64_t EchoWaiter::take_stray() {
  std::lock_guard lock(mutex_);
  return std::exchange(stray_, 0);
}

}  // namespace gpgstack::transport::bench
