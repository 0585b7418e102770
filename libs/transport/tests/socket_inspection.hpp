#pragma once
// The IP sockets this process has open and the local address each is bound to,
// read from /proc: the inodes behind /proc/self/fd, looked up in this network
// namespace's /proc/self/net/{udp,udp6,tcp,tcp6}.
#include <arpa/inet.h>
#include <dirent.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace gpgstack::transport::testing {

struct SocketInfo {
  std::string table;  ///< udp, udp6, tcp, tcp6
  std::string local_address;
  unsigned port = 0;
  bool loopback = false;
};

inline std::set<unsigned long> own_socket_inodes() {
  std::set<unsigned long> inodes;
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return inodes;
  while (dirent* e = readdir(dir)) {
    char target[256];
    const std::string path = std::string("/proc/self/fd/") + e->d_name;
    const ssize_t n = readlink(path.c_str(), target, sizeof target - 1);
    if (n <= 0) continue;
    target[n] = '\0';
    unsigned long inode = 0;
    if (std::sscanf(target, "socket:[%lu]", &inode) == 1) inodes.insert(inode);
  }
  closedir(dir);
  return inodes;
}

inline std::vector<SocketInfo> own_ip_sockets() {
  const std::set<unsigned long> mine = own_socket_inodes();
  std::vector<SocketInfo> out;
  for (const char* table : {"udp", "udp6", "tcp", "tcp6"}) {
    std::ifstream in(std::string("/proc/self/net/") + table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state, queues, timer, retransmit, uid, timeout;
      unsigned long inode = 0;
      fields >> slot >> local >> remote >> state >> queues >> timer >> retransmit >> uid >>
          timeout >> inode;
      if (!mine.count(inode)) continue;
      SocketInfo s;
      s.table = table;
      const auto colon = local.find(':');
      const std::string hex = local.substr(0, colon);
      s.port = static_cast<unsigned>(std::stoul(local.substr(colon + 1), nullptr, 16));
      char text[INET6_ADDRSTRLEN] = {};
      if (hex.size() == 8) {  // IPv4, in host byte order as printed by the kernel
        in_addr a{};
        a.s_addr = static_cast<in_addr_t>(std::stoul(hex, nullptr, 16));
        inet_ntop(AF_INET, &a, text, sizeof text);
        s.loopback = (ntohl(a.s_addr) >> 24) == 127;
      } else {  // IPv6: four 32-bit words, each in host byte order
        in6_addr a{};
        for (int w = 0; w < 4; ++w) {
          const auto word =
              static_cast<std::uint32_t>(std::stoul(hex.substr(8 * w, 8), nullptr, 16));
          std::memcpy(&a.s6_addr[4 * w], &word, 4);
        }
        inet_ntop(AF_INET6, &a, text, sizeof text);
        s.loopback = IN6_IS_ADDR_LOOPBACK(&a);
      }
      s.local_address = text;
      out.push_back(s);
    }
  }
  return out;
}

/// Multicast groups joined on any interface of this namespace (from /proc/net/igmp),
/// apart from 224.0.0.1, which every interface is in.
inline std::vector<std::string> joined_multicast_groups() {
  std::vector<std::string> groups;
  std::ifstream in("/proc/self/net/igmp");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string first;
    fields >> first;
    if (first.size() == 8 && line.find_first_not_of(" \t") > 0) {  // a group line
      in_addr a{};
      a.s_addr = static_cast<in_addr_t>(std::stoul(first, nullptr, 16));
      char text[INET_ADDRSTRLEN] = {};
      inet_ntop(AF_INET, &a, text, sizeof text);
      if (std::string(text) != "224.0.0.1") groups.push_back(text);
    }
  }
  return groups;
}

}  // namespace gpgstack::transport::testing
