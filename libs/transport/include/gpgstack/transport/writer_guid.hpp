#pragma once
// The RTPS GUID of a DDS writer: the 12-byte prefix of its participant and the
// 4-byte entity id. It is on the wire, so both vendors see the same GUID for one
// writer, which is what lets a reader tell one writer of a topic from another.
#include <array>
#include <cstdint>
#include <string>

namespace gpgstack::transport {

struct WriterGuid {
  std::array<std::uint8_t, 16> bytes{};

  /// All zero: no writer known (a backend that could not tell).
  bool empty() const;
  /// "pppppppp.pppppppp.pppppppp|eeeeeeee" (hex): prefix, then entity id.
  std::string to_string() const;
  bool operator==(const WriterGuid&) const = default;
};

}  // namespace gpgstack::transport
