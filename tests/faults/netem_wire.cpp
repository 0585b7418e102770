// gpgstack-netem-wire: a point-to-point IP link between two TUN devices that
// drops, delays and jitters packets, for the network-impairment test. It does
// what `tc qdisc add ... netem delay D J loss P` does on a veth pair, for kernels
// built without the netem qdisc (tc: "Specified qdisc kind is unknown").
//
//   gpgstack-netem-wire --a gpa --b gpb [--delay-ms D] [--jitter-ms J] [--loss P]
//                       [--seed S] --duration-s T
//
// Creates both TUN devices (IP packets, no packet-information header) in the
// network namespace it runs in and prints "ready" once they exist: the caller
// moves each into its host's namespace and gives it an address. Then every packet
// read from one device is dropped with probability P or written to the other one
// D ± J ms later (uniform; packets may overtake each other, as with netem's
// jitter). Stops after T s, or on SIGINT/SIGTERM, and prints what it forwarded
// and dropped each way. Exit 2 for bad options or when a device cannot be made.
#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

// Opens /dev/net/tun as the TUN device `name`; -1 and a message on failure.
int open_tun(const std::string& name) {
  const int fd = ::open("/dev/net/tun", O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    std::fprintf(stderr, "gpgstack-netem-wire: /dev/net/tun: %s\n", std::strerror(errno));
    return -1;
  }
  ifreq request{};
  request.ifr_flags = IFF_TUN | IFF_NO_PI;
  std::snprintf(request.ifr_name, IFNAMSIZ, "%s", name.c_str());
  if (::ioctl(fd, TUNSETIFF, &request) < 0) {
    std::fprintf(stderr, "gpgstack-netem-wire: cannot make TUN device '%s': %s\n", name.c_str(),
                 std::strerror(errno));
    ::close(fd);
    return -1;
  }
  return fd;
}

struct Direction {
  const char* name = "";
  int from = -1, to = -1;
  std::multimap<Clock::time_point, std::vector<unsigned char>> in_flight;
  std::uint64_t read = 0, dropped = 0, written = 0, write_errors = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-netem-wire: a lossy, delaying link between two TUN devices"};
  std::string a_name, b_name;
  double delay_ms = 0, jitter_ms = 0, loss = 0, duration_s = 0;
  unsigned seed = 1;
  app.add_option("--a", a_name, "first TUN device's name")->required();
  app.add_option("--b", b_name, "second TUN device's name")->required();
  app.add_option("--delay-ms", delay_ms, "one-way delay")->check(CLI::Range(0.0, 10000.0));
  app.add_option("--jitter-ms", jitter_ms, "uniform ± jitter")->check(CLI::Range(0.0, 10000.0));
  app.add_option("--loss", loss, "drop probability, 0 … 1")->check(CLI::Range(0.0, 1.0));
  app.add_option("--seed", seed, "of the drop and jitter draws (a run repeats with it)");
  app.add_option("--duration-s", duration_s, "stop after this")
      ->required()
      ->check(CLI::Range(0.1, 86400.0));
  CLI11_PARSE(app, argc, argv);
  if (a_name.size() >= IFNAMSIZ || b_name.size() >= IFNAMSIZ || a_name == b_name) {
    std::fprintf(stderr, "gpgstack-netem-wire: --a and --b: two names of at most %d characters\n",
                 IFNAMSIZ - 1);
    return 2;
  }
  if (jitter_ms > delay_ms) {
    std::fprintf(stderr, "gpgstack-netem-wire: --jitter-ms %.1f exceeds --delay-ms %.1f\n",
                 jitter_ms, delay_ms);
    return 2;
  }
  const int a = open_tun(a_name), b = open_tun(b_name);
  if (a < 0 || b < 0) return 2;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("ready\n");
  std::fflush(stdout);

  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Direction directions[2];
  directions[0].name = "a->b";
  directions[0].from = a;
  directions[0].to = b;
  directions[1].name = "b->a";
  directions[1].from = b;
  directions[1].to = a;
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(duration_s));
  std::vector<unsigned char> buffer(65536);
  while (!g_stop && Clock::now() < end) {
    // Sleep until a packet arrives or the next one in flight is due.
    Clock::time_point wake = std::min(end, Clock::now() + std::chrono::milliseconds(100));
    for (const Direction& d : directions)
      if (!d.in_flight.empty()) wake = std::min(wake, d.in_flight.begin()->first);
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(wake - Clock::now());
    pollfd fds[2] = {{a, POLLIN, 0}, {b, POLLIN, 0}};
    if (::poll(fds, 2, static_cast<int>(std::max<std::int64_t>(0, wait.count()))) < 0 &&
        errno != EINTR) {
      std::fprintf(stderr, "gpgstack-netem-wire: poll: %s\n", std::strerror(errno));
      return 1;
    }
    for (Direction& d : directions) {
      while (true) {
        const ssize_t n = ::read(d.from, buffer.data(), buffer.size());
        if (n <= 0) break;  // EAGAIN: nothing more queued
        ++d.read;
        if (unit(random) < loss) {
          ++d.dropped;
          continue;
        }
        const double ms = delay_ms + jitter_ms * (2.0 * unit(random) - 1.0);
        d.in_flight.emplace(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double, std::milli>(ms)),
                            std::vector<unsigned char>(buffer.begin(), buffer.begin() + n));
      }
      const Clock::time_point now = Clock::now();
      while (!d.in_flight.empty() && d.in_flight.begin()->first <= now) {
        const std::vector<unsigned char>& packet = d.in_flight.begin()->second;
        if (::write(d.to, packet.data(), packet.size()) == static_cast<ssize_t>(packet.size()))
          ++d.written;
        else
          ++d.write_errors;  // the far device is down: as a cable pulled out
        d.in_flight.erase(d.in_flight.begin());
      }
    }
  }
  for (const Direction& d : directions)
    std::printf("%s: %llu packets read, %llu dropped (%.1f %%), %llu delivered, %llu not\n", d.name,
                static_cast<unsigned long long>(d.read), static_cast<unsigned long long>(d.dropped),
                d.read ? 100.0 * static_cast<double>(d.dropped) / static_cast<double>(d.read) : 0.0,
                static_cast<unsigned long long>(d.written),
                static_cast<unsigned long long>(d.write_errors + d.in_flight.size()));
  ::close(a);
  ::close(b);
  return 0;
}
