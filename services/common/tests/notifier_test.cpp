// The events a service notifies its launcher of: one line each, in the fixed
// grammar, on the inherited descriptor; concurrent events
// (DDS listener threads) never interleave.
#include "gpgstack/service/notifier.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <vector>

namespace gpgstack::service {
namespace {

struct Pipe {
  int fds[2] = {-1, -1};
  Pipe() {
    EXPECT_EQ(::pipe(fds), 0);
    ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  }
  ~Pipe() {
    ::close(fds[0]);
    ::close(fds[1]);
  }
  std::string read_all() const {
    std::string out;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
      out.append(buffer, static_cast<std::size_t>(n));
    return out;
  }
};

TEST(Notifier, WritesEachEventAsOneLineOfItsGrammar) {
  Pipe p;
  const Notifier n(p.fds[1]);
  ASSERT_TRUE(n.enabled());
  n.ready();
  n.matched(true, "gpgstack/plan/red", 1);
  n.matched(false, "gpgstack/parameter_estimates/red", 2);
  n.cycle(10);
  n.plan(11, "fallback-shifted", "late");
  n.event("new-run 0");
  n.stopped();
  EXPECT_EQ(p.read_all(),
            "ready\nmatched writer gpgstack/plan/red 1\n"
            "matched reader gpgstack/parameter_estimates/red 2\ncycle 10\n"
            "plan 11 fallback-shifted late\nnew-run 0\nstopped\n");
}

TEST(Notifier, EventsFromManyThreadsNeverInterleave) {
  Pipe p;
  const Notifier n(p.fds[1]);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&n, t] {
      for (int i = 0; i < 100; ++i)
        n.matched(t % 2 == 0, "gpgstack/plan/car" + std::to_string(t), i);
    });
  for (std::thread& t : threads) t.join();
  const std::string all = p.read_all();
  std::size_t lines = 0, at = 0;
  for (std::size_t end; (end = all.find('\n', at)) != std::string::npos; at = end + 1, ++lines)
    EXPECT_EQ(all.compare(at, 8, "matched "), 0) << all.substr(at, end - at);
  EXPECT_EQ(lines, 400u);
  EXPECT_EQ(at, all.size());
}

}  // namespace
}  // namespace gpgstack::service
