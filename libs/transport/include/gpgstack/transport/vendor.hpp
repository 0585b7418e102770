#pragma once
// The DDS implementations gpgstack runs on. A process picks one at run time
// (config or --dds); Fast DDS and Cyclone DDS processes talk to each other.
#include "gpgstack/names/name_table.hpp"

#include <string_view>

namespace gpgstack::transport {

enum class Vendor { FastDds, CycloneDds };

/// "fastdds" or "cyclonedds", the names --dds and config files use.
inline constexpr names::NameTable kVendorNames{
    std::pair{Vendor::FastDds, std::string_view("fastdds")},
    std::pair{Vendor::CycloneDds, std::string_view("cyclonedds")}};

inline const char* to_string(Vendor vendor) { return kVendorNames.name(vendor).data(); }
/// Parses those names; throws std::invalid_argument naming the bad value.
Vendor parse_vendor(std::string_view name);

}  // namespace gpgstack::transport
