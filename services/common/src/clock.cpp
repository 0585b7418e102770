#include "gpgstack/service/clock.hpp"

#include <ctime>

namespace gpgstack::service {

std::int64_t SystemClock::stamp_now_ns() const {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

const SystemClock& SystemClock::instance() {
  static const SystemClock clock;
  return clock;
}

}  // namespace gpgstack::service
