#include "gpgstack/transport/vendor.hpp"

#include <stdexcept>
#include <string>

namespace gpgstack::transport {

const char* to_string(Vendor vendor) {
  switch (vendor) {
    case Vendor::FastDds: return "fastdds";
    case Vendor::CycloneDds: return "cyclonedds";
  }
  return "unknown";
}

Vendor parse_vendor(std::string_view name) {
  if (name == "fastdds") return Vendor::FastDds;
  if (name == "cyclonedds") return Vendor::CycloneDds;
  throw std::invalid_argument("unknown DDS vendor '" + std::string(name) +
                              "': expected fastdds or cyclonedds");
}

}  // namespace gpgstack::transport
