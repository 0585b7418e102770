#include "gpgstack/config/node.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace gpgstack::config {

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ":0: (file): cannot open it (" + std::strerror(errno) + ")");
  std::string text;
  char buffer[65536];
  while (in) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw ConfigError(path + ":0: (file): longer than the limit of " + std::to_string(max_bytes) +
                        " bytes for a config file");
  }
  if (in.bad()) throw ConfigError(path + ":0: (file): read error");
  return text;
}

Document Document::parse(std::string_view text, std::string origin) {
  auto name = std::make_shared<const std::string>(std::move(origin));
  if (text.find('\0') != std::string_view::npos)
    throw ConfigError(*name + ":0: (file): contains NUL bytes: not a text file");
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    // Parse errors (and yaml-cpp's own nesting-depth limit) carry their place.
    throw ConfigError(*name + ":" + std::to_string(e.mark.line + 1) +
                      ": (yaml): not valid YAML: " + e.msg);
  }
  return Document(std::move(root), std::move(name));
}

Document Document::load(const std::string& path, std::size_t max_bytes) {
  return parse(read_text_file(path, max_bytes), path);
}

Node Document::root() const {
  if (!root_.IsDefined() || root_.IsNull())
    throw ConfigError(*origin_ + ":1: (top level): the document is empty");
  return Node(root_, origin_, "", 1);
}

}  // namespace gpgstack::config
