#pragma once
// Sizes on the wire that follow from the bounds of gpgstack/messages/limits.hpp.
#include <cstdint>

namespace gpgstack::transport {

/// Largest serialized sample (with its 4-byte encapsulation) a gpgstack process
/// sends or accepts on Cyclone DDS (Internal/MaxSampleSize). The largest valid
/// message is a Plan at the bounds (kMaxHorizon stages, kMaxPlayers predictions):
/// 53 772 bytes; 64 KiB leaves 20 % margin. transport_bounds_test checks that
/// every type's maximum serialized size fits. On Fast DDS each reader's limit is
/// its own type's maximum serialized size (fastdds_bounded_type.hpp).
inline constexpr std::uint32_t kMaxSampleSize = 64 * 1024;

}  // namespace gpgstack::transport
