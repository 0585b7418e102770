#pragma once
// The QoS a topic is used with, vendor-neutral. Every field is set explicitly on
// both vendors (their defaults differ: Fast DDS writers are transient-local and
// readers best-effort), so a Fast DDS and a Cyclone DDS endpoint of the same
// profile match.
#include <chrono>
#include <string>
#include <string_view>

namespace gpgstack::transport {

enum class Reliability { BestEffort, Reliable };
enum class Durability { Volatile, TransientLocal };

struct Qos {
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  /// KEEP_LAST depth per instance (writer history and reader queue).
  int history_depth = 1;
  /// Longest gap between two samples of an instance; zero: no deadline.
  std::chrono::nanoseconds deadline{0};
  /// Automatic liveliness lease; zero: infinite.
  std::chrono::nanoseconds liveliness_lease{0};

  /// Empty when valid, else what is wrong, naming the field.
  std::string check() const;
  bool operator==(const Qos&) const = default;
};

/// The named profiles of gpgstack's topics:
///   "state"              world state: best-effort, keep-last 1, deadline 300 ms
///                        (the 200 ms cycle plus jitter)
///   "plan"               reliable, keep-last 1, deadline 300 ms
///   "estimates"          learner output: reliable, transient-local, keep-last 1
///   "vehicle_parameters" V2V parameters: reliable, transient-local, keep-last 1
///   "telemetry"          reliable, keep-last 16
/// Throws std::invalid_argument for an unknown name (listing the known ones).
Qos qos_profile(std::string_view name);

}  // namespace gpgstack::transport
