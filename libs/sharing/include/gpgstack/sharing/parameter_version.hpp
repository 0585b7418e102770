#pragma once
// The version of a car's shared parameters: receivers keep the newest and refuse
// older ones, so a version must grow across the sender's restarts, and a forged
// one far ahead must not lock the real sender out. A version is the sender's
// start time in its high bits and the changes since in its low bits:
//
//   version = (start time, ms since the Unix epoch) << 22  |  changes since start
//
// 42 bits of milliseconds last until the year 2109; 22 bits are 4 million changes
// per run. A restarted car starts from a later time, so its first version is newer
// than any of its last run's; a version whose start time lies ahead of the
// receiver's clock (beyond the stamp tolerance) cannot be a real sender's, and is
// refused (Rejection::ImplausibleVersion) rather than adopted.
#include <cstdint>
#include <string>

namespace gpgstack::sharing {

inline constexpr int kVersionChangeBits = 22;

/// The first version of a sender that started at `start_ns` (stamp clock).
std::uint64_t first_version(std::int64_t start_ns);
/// When the sender of `version` started, ns of the stamp clock (0 for versions
/// made without a start time, such as the small numbers of tests).
std::int64_t version_start_ns(std::uint64_t version);
/// The changes since the sender started (the low bits): 1 for its first version.
std::uint64_t version_changes(std::uint64_t version);
/// For logs: "2 (run of 1798157643.123 s)", or the bare number for a version made
/// without a start time.
std::string version_text(std::uint64_t version);

}  // namespace gpgstack::sharing
