#pragma once
// The repository's merging scenario as the tests read it: its path, its text, and
// its text with one edit (for the tests of malformed and changed scenarios).
#include "gpgstack/scenario/scenario.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace gpgstack::scenario::testing {

inline std::string merging_path() {
  return std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml";
}

inline std::string merging_text() {
  std::ifstream in(merging_path());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The merging file with the first occurrence of `from` replaced by `to`.
inline std::string merging_with(const std::string& from, const std::string& to) {
  std::string text = merging_text();
  const auto at = text.find(from);
  if (at == std::string::npos) return "replacement target not found: " + from;
  return text.replace(at, from.size(), to);
}

}  // namespace gpgstack::scenario::testing
