#pragma once
// A service's figures for the telemetry service (idl/telemetry.idl).
#include "gpgstack/messages/limits.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gpgstack::messages {

/// Longest names the IDL's bounded strings carry (see limits.hpp).
inline constexpr std::size_t kMaxServiceName = limits::kMaxServiceName;
inline constexpr std::size_t kMaxFigureName = limits::kMaxFigureName;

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
