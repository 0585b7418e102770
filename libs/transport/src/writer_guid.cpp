#include "gpgstack/transport/writer_guid.hpp"

#include <algorithm>
#include <cstdio>

namespace gpgstack::transport {

bool WriterGuid::empty() const {
  return std::all_of(bytes.begin(), bytes.end(), [](std::uint8_t b) { return b == 0; });
}

std::string WriterGuid::to_string() const {
  std::string out;
  out.reserve(35);
  char hex[3];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i == 12)
      out += '|';
    else if (i > 0 && i % 4 == 0)
      out += '.';
    std::snprintf(hex, sizeof hex, "%02x", bytes[i]);
    out += hex;
  }
  return out;
}

}  // namespace gpgstack::transport
