#pragma once
// Small helpers for the Options::check() functions: each returns a message naming
// the field and the rule it breaks, or an empty string.
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

namespace gpgstack::solver::detail {

// Field names are string_views and the message is built only on failure, so a
// passing check allocates nothing (it runs at the start of every solve).
template <class T>
std::string require(bool ok, std::string_view field, T value, const char* rule,
                    std::string_view prefix = {}) {
  if (ok) return {};
  std::ostringstream err;
  if (!prefix.empty()) err << prefix << '.';
  err << field << " = " << value << " is out of range: must be " << rule;
  return err.str();
}

inline std::string positive(std::string_view field, double v, std::string_view prefix = {}) {
  return require(std::isfinite(v) && v > 0, field, v, "finite and > 0", prefix);
}

inline std::string in_open_unit(std::string_view field, double v) {
  return require(v > 0 && v < 1, field, v, "in (0, 1)");
}

/// First non-empty message of a list.
template <class... S>
std::string first_error(const S&... messages) {
  std::string out;
  ((out.empty() && !messages.empty() ? (out = messages, 0) : 0), ...);
  return out;
}

}  // namespace gpgstack::solver::detail
