#include "gpgstack/service/notifier.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

namespace gpgstack::service {

const Notifier& Notifier::instance() {
  static const Notifier notifier = [] {
    const char* text = std::getenv("GPGSTACK_NOTIFY_FD");
    if (text == nullptr || *text == '\0') return Notifier(-1);
    char* end = nullptr;
    const long fd = std::strtol(text, &end, 10);
    if (*end != '\0' || fd < 0 || fd > 1'000'000) {
      std::fprintf(stderr, "GPGSTACK_NOTIFY_FD='%s' is no file descriptor: nothing is notified\n",
                   text);
      return Notifier(-1);
    }
    return Notifier(static_cast<int>(fd));
  }();
  return notifier;
}

void Notifier::matched(bool writer, std::string_view topic, std::int64_t count) const {
  if (!enabled()) return;
  line(std::string(writer ? "matched writer " : "matched reader ") + std::string(topic) + " " +
       std::to_string(count));
}

void Notifier::cycle(std::uint64_t cycle) const {
  if (enabled()) line("cycle " + std::to_string(cycle));
}

void Notifier::plan(std::uint64_t cycle, std::string_view status, std::string_view why) const {
  if (!enabled()) return;
  char buffer[96];
  const int n = std::snprintf(
      buffer, sizeof buffer, "plan %llu %.*s %.*s", static_cast<unsigned long long>(cycle),
      static_cast<int>(status.size()), status.data(), static_cast<int>(why.size()), why.data());
  if (n > 0)
    line(std::string_view(buffer,
                          std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buffer - 1)));
}

void Notifier::line(std::string_view text) const {
  if (!enabled()) return;
  char buffer[512];  // one write: atomic on a pipe (PIPE_BUF is 4096)
  const std::size_t n = std::min(text.size(), sizeof buffer - 1);
  std::memcpy(buffer, text.data(), n);
  buffer[n] = '\n';
  if (::write(fd_, buffer, n + 1) < 0) {
    static std::atomic<bool> reported{false};  // once: a launcher gone is not news per event
    if (!reported.exchange(true)) {
      std::fprintf(stderr, "cannot notify on GPGSTACK_NOTIFY_FD %d: %s\n", fd_,
                   std::strerror(errno));
    }
  }
}

}  // namespace gpgstack::service
