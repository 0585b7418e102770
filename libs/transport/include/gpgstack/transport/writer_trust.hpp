#pragma once
// Which writers a reader accepts: trust per topic and per sender. Well-formed
// samples from the wrong writer are as harmful as malformed ones (a forged plan
// with the car's vehicle id drives the car), so every reader of a single-source
// topic accepts one writer per key and refuses and counts every other writer's
// samples (EndpointStatus::foreign, EventKind::ForeignWriter, a rate-limited log
// line with both GUIDs).
//
// Who may write each topic, and what its readers enforce by default:
//
//   topic                          writer                    readers accept
//   gpgstack/world_state           perception (one process)  one writer
//   gpgstack/plan/<car>            the car's own planner     one writer per vehicle_id
//   gpgstack/parameter_estimates/<car>  the car's own learner  one writer per estimator_id
//   (one topic per car, car_topics.hpp; the services also refuse a sample there
//   that names another car than the topic's)
//   gpgstack/vehicle_parameters/*  each car, on its topic    one writer per vehicle_id
//                                                            (and, under DDS Security, only
//                                                            the car's identity may write)
//   gpgstack/telemetry             every service             any writer
//
// Without DDS Security this is trust on first use: the first writer that delivers
// a valid sample of a key holds it while it keeps delivering; after
// `release_after` of silence (a killed and restarted process gets a new GUID) the
// next writer may take the key. A reader can also be given the one writer it
// accepts (`only`, e.g. a process watching for a second source of its own topic).
// An attacker that writes first, or while the real writer is silent, still wins a
// key; it is then the real writer that is counted as foreign, so it shows. DDS
// Security (access control by the fleet's permissions) is what binds a topic to an
// identity.
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"
#include "gpgstack/transport/writer_guid.hpp"

#include <chrono>
#include <cstdint>
#include <type_traits>

namespace gpgstack::transport {

struct WriterTrust {
  enum class Mode {
    AnyWriter,  ///< every writer's samples are accepted
    OnePerKey,  ///< one writer per key (source_key), as above
  };
  Mode mode = Mode::AnyWriter;
  /// OnePerKey: a key's writer is released after this long without a valid
  /// sample from it. Default 1 s: five cycles of the 200 ms loop, longer than any
  /// gap of a live writer, shorter than a restart.
  std::chrono::nanoseconds release_after = std::chrono::seconds(1);
  /// OnePerKey: when set, the only writer accepted for every key, never released.
  WriterGuid only = {};

  static WriterTrust any_writer() { return {}; }
  static WriterTrust one_per_key(std::chrono::nanoseconds release = std::chrono::seconds(1)) {
    return {Mode::OnePerKey, release, {}};
  }
  static WriterTrust only_writer(const WriterGuid& writer) {
    return {Mode::OnePerKey, std::chrono::nanoseconds::max(), writer};
  }
};

/// The key a sample's writer is pinned by (the table above).
inline std::int64_t source_key(const messages::WorldState&) { return 0; }
inline std::int64_t source_key(const messages::Plan& m) { return m.vehicle_id; }
inline std::int64_t source_key(const messages::ParameterEstimates& m) { return m.estimator_id; }
inline std::int64_t source_key(const messages::VehicleParameters& m) { return m.vehicle_id; }
inline std::int64_t source_key(const messages::Telemetry&) { return 0; }

/// The readers' default of each message type (the table above).
template <class T>
WriterTrust default_trust() {
  if constexpr (std::is_same_v<T, messages::WorldState> || std::is_same_v<T, messages::Plan> ||
                std::is_same_v<T, messages::ParameterEstimates> ||
                std::is_same_v<T, messages::VehicleParameters>)
    return WriterTrust::one_per_key();
  else
    return WriterTrust::any_writer();
}

}  // namespace gpgstack::transport
