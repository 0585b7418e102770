// Why this exists: Cyclone DDS 0.10 binds its unicast receive sockets to the
// wildcard address (0.0.0.0) whatever interface it is configured for, and has no
// option to bind them to the interface address. A loopback-only participant would
// then still accept RTPS packets from any host on the network: an unknown peer
// could inject samples. So once a loopback-only participant exists, this process's
// wildcard binds are turned into loopback binds: this file defines bind(), which
// the executable exports and the DDS libraries resolve to ahead of libc's, and
// forwards to libc's bind() (found with dlsym(RTLD_NEXT)).
//
// Only the wildcard address is rewritten; a bind to a concrete address is left as
// it is. The guard stays on for the life of the process, and a participant with a
// non-loopback network config is refused while it is on (participant.cpp).
#include "loopback_bind_guard.hpp"

#include <dlfcn.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace gpgstack::transport::detail {
namespace {
std::atomic<bool> guard_on{false};
}  // namespace

void enable_loopback_bind_guard() { guard_on.store(true); }
bool loopback_bind_guard_enabled() { return guard_on.load(); }

}  // namespace gpgstack::transport::detail

extern "C" int bind(int fd, const struct sockaddr* addr, socklen_t len) {
  using BindFn = int (*)(int, const struct sockaddr*, socklen_t);
  static const BindFn libc_bind = reinterpret_cast<BindFn>(dlsym(RTLD_NEXT, "bind"));
  if (libc_bind == nullptr) {
    errno = ENOSYS;
    return -1;
  }
  if (addr != nullptr && gpgstack::transport::detail::guard_on.load()) {
    if (addr->sa_family == AF_INET && len >= static_cast<socklen_t>(sizeof(sockaddr_in))) {
      sockaddr_in a;
      std::memcpy(&a, addr, sizeof a);
      if (a.sin_addr.s_addr == htonl(INADDR_ANY)) {
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return libc_bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
      }
    } else if (addr->sa_family == AF_INET6 && len >= static_cast<socklen_t>(sizeof(sockaddr_in6))) {
      sockaddr_in6 a;
      std::memcpy(&a, addr, sizeof a);
      if (std::memcmp(&a.sin6_addr, &in6addr_any, sizeof a.sin6_addr) == 0) {
        a.sin6_addr = in6addr_loopback;
        return libc_bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
      }
    }
  }
  return libc_bind(fd, addr, len);
}
