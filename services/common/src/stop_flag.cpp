#include "gpgstack/service/stop_flag.hpp"

#include <csignal>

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

}  // namespace gpgstack::service
