#pragma once
// Clean shutdown on SIGINT and SIGTERM: the handler only sets a flag and wakes the
// waiters; a service's loop checks stop_requested() between cycles, finishes the
// cycle in progress, flushes what it writes and returns 0.
#include <atomic>

namespace gpgstack::service {

class StopFlag {
 public:
  /// Installs the SIGINT/SIGTERM handlers (once per process) and returns the flag.
  static StopFlag& install();
  /// A flag no signal sets: for tests, which call request() themselves.
  StopFlag() = default;
  StopFlag(const StopFlag&) = delete;
  StopFlag& operator=(const StopFlag&) = delete;

  bool stop_requested() const { return stop_.load(std::memory_order_acquire); }
  void request() { stop_.store(true, std::memory_order_release); }
  /// The signal that set the flag, or 0.
  int signal_number() const { return signal_.load(); }

 private:
  static void handle(int signal);
  std::atomic<bool> stop_{false};
  std::atomic<int> signal_{0};
};

}  // namespace gpgstack::service
