#include "gpgstack/transport/config_file.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace gpgstack::transport {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& why) const {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw std::invalid_argument(path_ + ":" + std::to_string(line) + ": " + key + ": " + why);
  }

  template <class T>
  T as(const YAML::Node& node, const std::string& key, const char* what) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, key, std::string("must be ") + what);
    }
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void read_dds(const Reader& r, const YAML::Node& node, ParticipantConfig& c) {
  if (!node.IsMap()) r.fail(node, "dds", "must be a map");
  for (const auto& entry : node) {
    const std::string key = "dds." + entry.first.as<std::string>();
    const YAML::Node& v = entry.second;
    if (key == "dds.vendor") {
      try {
        c.vendor = parse_vendor(r.as<std::string>(v, key, "a string"));
      } catch (const std::invalid_argument& e) {
        r.fail(v, key, e.what());
      }
    } else if (key == "dds.domain_id") {
      c.domain_id = r.as<int>(v, key, "an integer");
    } else if (key == "dds.name") {
      c.name = r.as<std::string>(v, key, "a string");
    } else {
      r.fail(entry.first, key, "unknown key (expected vendor, domain_id, name)");
    }
  }
}

void read_network(const Reader& r, const YAML::Node& node, NetworkConfig& c) {
  if (!node.IsMap()) r.fail(node, "network", "must be a map");
  for (const auto& entry : node) {
    const std::string key = "network." + entry.first.as<std::string>();
    const YAML::Node& v = entry.second;
    if (key == "network.interfaces" || key == "network.peers") {
      if (!v.IsSequence()) r.fail(v, key, "must be a list of IPv4 addresses");
      (key == "network.interfaces" ? c.interfaces : c.peers) =
          r.as<std::vector<std::string>>(v, key, "a list of IPv4 addresses");
    } else if (key == "network.multicast") {
      c.multicast = r.as<bool>(v, key, "true or false");
    } else if (key == "network.max_participants") {
      c.max_participants = r.as<int>(v, key, "an integer");
    } else {
      r.fail(entry.first, key,
             "unknown key (expected interfaces, peers, multicast, max_participants)");
    }
  }
}

}  // namespace

ParticipantConfig load_participant_config(const std::string& path) {
  const Reader r(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) r.fail(root, "(top)", "must be a map with 'dds' and 'network' sections");
  ParticipantConfig c;
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key == "dds")
      read_dds(r, entry.second, c);
    else if (key == "network")
      read_network(r, entry.second, c.network);
    else
      r.fail(entry.first, key, "unknown section (expected dds, network)");
  }
  if (std::string e = c.check(); !e.empty()) r.fail(root, "config", e);
  return c;
}

}  // namespace gpgstack::transport
