#include "pong_process.hpp"

#include "bench_messages.hpp"
#include "bench_qos.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <string>

namespace gpgstack::transport::bench {

int run_pong(const Options& o, PongFactory make) {
  // Blocked before any DDS thread exists, so that only sigtimedwait below sees them.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the ping
  if (getppid() != static_cast<pid_t>(o.parent_pid)) return 3;

  const gt::Vendor vendor = gt::parse_vendor(o.pong.at(0));
  const Api api = parse_api(o.pong.at(1));
  const Topics topics(o.topic_prefix);
  const Setup s{o.domain, bench_qos(o.qos), topics.ping, topics.pong,
                std::string("bench-pong-") + gt::to_string(vendor) + "-" + to_string(api)};
  std::unique_ptr<PongSide> pong;
  try {
    pong = make(vendor, api, s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pong (%s %s): %s\n", gt::to_string(vendor), to_string(api), e.what());
    return 2;
  }
  timespec limit{o.child_timeout_s, 0};
  int sig = -1;
  do sig = sigtimedwait(&stop, nullptr, &limit);
  while (sig < 0 && errno == EINTR);
  const std::int64_t failed = pong->failed_echoes();
  pong.reset();
  if (sig < 0) {
    std::fprintf(stderr, "pong (%s %s): not stopped within %d s, exiting\n", gt::to_string(vendor),
                 to_string(api), o.child_timeout_s);
    return 4;
  }
  if (failed > 0) {
    std::fprintf(stderr, "pong (%s %s): %lld echoes failed to write\n", gt::to_string(vendor),
                 to_string(api), static_cast<long long>(failed));
    return 5;
  }
  return 0;
}

}  // namespace gpgstack::transport::bench
