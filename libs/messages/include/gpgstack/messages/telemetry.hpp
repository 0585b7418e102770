#pragma once
// A service's figures for the telemetry service (idl/telemetry.idl).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gpgstack::messages {

/// Longest names the IDL's bounded strings carry.
inline constexpr std::size_t kMaxServiceName = 32;
inline constexpr std::size_t kMaxFigureName = 48;

struct Figure {
  std::string name;
  double value = 0.0;
  bool operator==(const Figure&) const = default;
};

struct Telemetry {
  std::string service;
  std::uint64_t sequence_number = 0;
  std::int64_t stamp_ns = 0;
  std::vector<Figure> figures;
  bool operator==(const Telemetry&) const = default;
};

}  // namespace gpgstack::messages
