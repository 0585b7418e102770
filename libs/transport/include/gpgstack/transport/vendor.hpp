#pragma once
// The DDS implementations gpgstack runs on. A process picks one at run time
// (config or --dds); Fast DDS and Cyclone DDS processes talk to each other.
#include <string_view>

namespace gpgstack::transport {

enum class Vendor { FastDds, CycloneDds };

/// "fastdds" or "cyclonedds", the names --dds and config files use.
const char* to_string(Vendor vendor);
/// Parses those names; throws std::invalid_argument naming the bad value.
Vendor parse_vendor(std::string_view name);

}  // namespace gpgstack::transport
