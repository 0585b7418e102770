#include "gpgstack/sharing/parameter_version.hpp"

#include <cstdio>

namespace gpgstack::sharing {

std::uint64_t first_version(std::int64_t start_ns) {
  const std::uint64_t start_ms =
      start_ns > 0 ? static_cast<std::uint64_t>(start_ns) / 1'000'000 : 0;
  return (start_ms << kVersionChangeBits) | 1u;
}

std::int64_t version_start_ns(std::uint64_t version) {
  const std::uint64_t start_ms = version >> kVersionChangeBits;
  // 2^42 ms fits in int64 ns (4.4e18 < 9.2e18).
  return static_cast<std::int64_t>(start_ms) * 1'000'000;
}

std::uint64_t version_changes(std::uint64_t version) {
  return version & ((std::uint64_t{1} << kVersionChangeBits) - 1);
}

std::string version_text(std::uint64_t version) {
  const std::uint64_t start_ms = version >> kVersionChangeBits;
  if (start_ms == 0) return std::to_string(version);
  char start[32];
  std::snprintf(start, sizeof start, "%llu.%03llu",
                static_cast<unsigned long long>(start_ms / 1000),
                static_cast<unsigned long long>(start_ms % 1000));
  return std::to_string(version_changes(version)) + " (run of " + start + " s)";
}

}  // namespace gpgstack::sharing
