#include "gpgstack/transport/network_config.hpp"

#include <arpa/inet.h>

#include <stdexcept>

namespace gpgstack::transport {
namespace {

bool parse_ipv4(const std::string& text, in_addr& out) {
  return inet_pton(AF_INET, text.c_str(), &out) == 1;
}

bool is_loopback(const std::string& text) {
  in_addr a{};
  return parse_ipv4(text, a) && (ntohl(a.s_addr) >> 24) == 127;
}

std::string check_addresses(const char* field, const std::vector<std::string>& list) {
  if (list.empty()) return std::string("network.") + field + " is empty";
  for (std::size_t i = 0; i < list.size(); ++i)
    if (std::string why = address_problem(list[i]); !why.empty())
      return std::string("network.") + field + "[" + std::to_string(i) + "] = '" + list[i] + "' " +
             why;
  return {};
}

}  // namespace

std::string address_problem(const std::string& text) {
  in_addr a{};
  if (!parse_ipv4(text, a)) return "is not an IPv4 address";
  const std::uint32_t host = ntohl(a.s_addr);
  if (host == 0 || (host >> 28) == 0xE)
    return "must be a unicast address (not 0.0.0.0 or multicast)";
  return {};
}

bool NetworkConfig::loopback_only() const {
  if (multicast) return false;
  for (const auto& a : interfaces)
    if (!is_loopback(a)) return false;
  for (const auto& a : peers)
    if (!is_loopback(a)) return false;
  return true;
}

std::string NetworkConfig::check() const {
  if (std::string e = check_addresses("interfaces", interfaces); !e.empty()) return e;
  if (std::string e = check_addresses("peers", peers); !e.empty()) return e;
  if (max_participants < 1 || max_participants > 120)
    return "network.max_participants = " + std::to_string(max_participants) +
           " must be in [1, 120]";
  return {};
}

}  // namespace gpgstack::transport
