#include "gpgstack/transport/vendor.hpp"

#include <stdexcept>
#include <string>

namespace gpgstack::transport {

Vendor parse_vendor(std::string_view name) {
  if (const std::optional<Vendor> v = kVendorNames.parse(name)) return *v;
  throw std::invalid_argument("unknown DDS vendor '" + std::string(name) + "': expected " +
                              kVendorNames.alternatives());
}

}  // namespace gpgstack::transport
