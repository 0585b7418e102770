#pragma once
// The vendor pairs a run covers, in the order of the table: each vendor with
// itself and, to show what crossing vendors costs, with the other.
#include "gpgstack/transport/vendor.hpp"

namespace gpgstack::transport::bench {

namespace gt = gpgstack::transport;

struct Pair {
  gt::Vendor ping, pong;
  const char* label;  ///< for the table
  const char* tag;    ///< for --only, topics and CSV
};

inline constexpr Pair kPairs[] = {
    {gt::Vendor::FastDds, gt::Vendor::FastDds, "Fast    <-> Fast", "fast-fast"},
    {gt::Vendor::CycloneDds, gt::Vendor::CycloneDds, "Cyclone <-> Cyclone", "cyclone-cyclone"},
    {gt::Vendor::FastDds, gt::Vendor::CycloneDds, "Fast    <-> Cyclone", "fast-cyclone"},
    {gt::Vendor::CycloneDds, gt::Vendor::FastDds, "Cyclone <-> Fast", "cyclone-fast"},
};

}  // namespace gpgstack::transport::bench
