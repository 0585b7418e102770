#pragma once
// Domain messages ↔ the C types idlc generates from idl/.
//
// Writing: CycloneOutbound<T>::fill points the C sample's sequences at the domain
// message's own vectors (Cyclone serializes inside dds_write and keeps no pointer),
// so only the nested structs need scratch storage, kept between writes.
// Reading: from_cyclone copies a (loaned) C sample into the domain type and returns
// why it cannot be represented (enum out of range, unterminated string), or empty.
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

#include "cyclone_idl/parameter_estimates.h"
#include "cyclone_idl/plan.h"
#include "cyclone_idl/telemetry.h"
#include "cyclone_idl/vehicle_parameters.h"
#include "cyclone_idl/world_state.h"

#include <string>
#include <vector>

namespace gpgstack::transport::cyclonedds {

template <class T>
struct CycloneBinding;

// deserialize_checks: what Cyclone's own deserializer checks in the type besides
// the CDR stream itself (it drops a sample that fails, see watch_undeserializable).
#define GPGSTACK_CYCLONE_BINDING(Type, checks)                                                \
  template <>                                                                                 \
  struct CycloneBinding<messages::Type> {                                                     \
    using Sample = gpgstack_dds_##Type;                                                       \
    static const dds_topic_descriptor_t* descriptor() { return &gpgstack_dds_##Type##_desc; } \
    static constexpr const char* deserialize_checks = checks;                                 \
  };
GPGSTACK_CYCLONE_BINDING(WorldState, "a vehicles[i].role that is not a VehicleRole")
GPGSTACK_CYCLONE_BINDING(Plan, "a status that is not a PlanStatus")
GPGSTACK_CYCLONE_BINDING(ParameterEstimates, "")
GPGSTACK_CYCLONE_BINDING(VehicleParameters, "")
GPGSTACK_CYCLONE_BINDING(Telemetry, "a service or figures[i].name longer than its bound")
#undef GPGSTACK_CYCLONE_BINDING

template <class T>
class CycloneOutbound;

template <>
class CycloneOutbound<messages::WorldState> {
 public:
  const gpgstack_dds_WorldState& fill(const messages::WorldState& in);

 private:
  gpgstack_dds_WorldState sample_{};
  std::vector<gpgstack_dds_VehicleState> vehicles_;
};

template <>
class CycloneOutbound<messages::Plan> {
 public:
  const gpgstack_dds_Plan& fill(const messages::Plan& in);

 private:
  gpgstack_dds_Plan sample_{};
  std::vector<gpgstack_dds_PredictedTrajectory> predictions_;
};

template <>
class CycloneOutbound<messages::ParameterEstimates> {
 public:
  const gpgstack_dds_ParameterEstimates& fill(const messages::ParameterEstimates& in);

 private:
  gpgstack_dds_ParameterEstimates sample_{};
  std::vector<gpgstack_dds_ParameterEstimate> estimates_;
};

template <>
class CycloneOutbound<messages::VehicleParameters> {
 public:
  const gpgstack_dds_VehicleParameters& fill(const messages::VehicleParameters& in);

 private:
  gpgstack_dds_VehicleParameters sample_{};
};

template <>
class CycloneOutbound<messages::Telemetry> {
 public:
  const gpgstack_dds_Telemetry& fill(const messages::Telemetry& in);

 private:
  gpgstack_dds_Telemetry sample_{};
  std::vector<gpgstack_dds_Figure> figures_;
};

std::string from_cyclone(const gpgstack_dds_WorldState& in, messages::WorldState& out);
std::string from_cyclone(const gpgstack_dds_Plan& in, messages::Plan& out);
std::string from_cyclone(const gpgstack_dds_ParameterEstimates& in,
                         messages::ParameterEstimates& out);
std::string from_cyclone(const gpgstack_dds_VehicleParameters& in,
                         messages::VehicleParameters& out);
std::string from_cyclone(const gpgstack_dds_Telemetry& in, messages::Telemetry& out);

}  // namespace gpgstack::transport::cyclonedds
