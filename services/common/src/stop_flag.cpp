#include "gpgstack/service/stop_flag.hpp"

#include <csignal>
#include <thread>

namespace gpgstack::service {
namespace {
StopFlag* g_installed = nullptr;
}  // namespace

void StopFlag::handle(int signal) {
  // Only async-signal-safe work here: two lock-free atomic stores.
  if (g_installed == nullptr) return;
  g_installed->signal_.store(signal);
  g_installed->stop_.store(true, std::memory_order_release);
}

StopFlag& StopFlag::install() {
  static StopFlag flag;
  if (g_installed == nullptr) {
    g_installed = &flag;
    struct sigaction action {};
    action.sa_handler = &StopFlag::handle;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR and loops re-check
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
  }
  return flag;
}

bool StopFlag::wait_for(std::chrono::nanoseconds duration) const {
  // Polls in short slices: a signal handler cannot notify a condition variable.
  const auto end = std::chrono::steady_clock::now() + duration;
  while (!stop_requested()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) return false;
    std::this_thread::sleep_for(
        std::min<std::chrono::nanoseconds>(end - now, std::chrono::milliseconds(5)));
  }
  return true;
}

}  // namespace gpgstack::service
