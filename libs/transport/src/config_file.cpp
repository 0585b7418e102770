#include "gpgstack/transport/config_file.hpp"

#include "gpgstack/config/node.hpp"

#include <filesystem>

namespace gpgstack::transport {
namespace {

using config::Map;
using config::Node;

void read_dds(const Node& node, ParticipantConfig& c) {
  Map m = node.map();
  if (const auto v = m.optional("vendor")) c.vendor = v->choice(kVendorNames);
  if (const auto v = m.optional("domain_id")) c.domain_id = v->int_in(0, 232);
  if (const auto v = m.optional("name")) c.name = v->text();
  m.finish();
}

std::vector<std::string> addresses(const Node& node) {
  std::vector<std::string> out;
  for (const Node& a : node.items(1, 64)) {
    out.push_back(a.text());
    if (const std::string why = address_problem(out.back()); !why.empty())
      a.fail("'" + out.back() + "' " + why);
  }
  return out;
}

void read_network(const Node& node, NetworkConfig& c) {
  Map m = node.map();
  if (const auto v = m.optional("interfaces")) c.interfaces = addresses(*v);
  if (const auto v = m.optional("peers")) c.peers = addresses(*v);
  if (const auto v = m.optional("multicast")) c.multicast = v->boolean();
  if (const auto v = m.optional("max_participants")) c.max_participants = v->int_in(1, 120);
  m.finish();
}

void read_security(const Node& node, const std::string& file, SecurityConfig& c) {
  Map m = node.map();
  if (const auto v = m.optional("fleet")) {
    c.fleet = v->text();
    // Relative to the config file, as a service config names its scenario.
    if (!c.fleet.empty() && !std::filesystem::path(c.fleet).is_absolute())
      c.fleet = (std::filesystem::path(file).parent_path() / c.fleet).lexically_normal().string();
  }
  if (const auto v = m.optional("identity")) c.identity = v->text();
  if (const auto v = m.optional("domain_vendor")) c.domain_vendor = v->choice(kVendorNames);
  m.finish();
}

ParticipantConfig read_participant_config(const config::Document& doc) {
  const Node root = doc.root();
  Map m = root.map();
  ParticipantConfig c;
  if (const auto dds = m.optional("dds")) read_dds(*dds, c);
  if (const auto network = m.optional("network")) read_network(*network, c.network);
  if (const auto security = m.optional("security"))
    read_security(*security, doc.origin(), c.security.emplace());
  m.finish();
  // The security files are checked when the participant is made: the identity
  // may still come from the command line or the service.
  ParticipantConfig without_security = c;
  without_security.security.reset();
  if (std::string e = without_security.check(); !e.empty()) root.fail(e);
  return c;
}

}  // namespace

ParticipantConfig load_participant_config(const std::string& path) {
  return read_participant_config(config::Document::load(path));
}

ParticipantConfig parse_participant_config(const std::string& yaml, const std::string& origin) {
  return read_participant_config(config::Document::parse(yaml, origin));
}

}  // namespace gpgstack::transport
