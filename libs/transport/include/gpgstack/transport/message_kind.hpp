#pragma once
// The message types the transport carries, and the DDS type and default topic
// name of each. Each vendor backend converts exactly these at its edge. Plans,
// estimates and shared parameters have one topic per car, the default topic
// followed by '/' and the car's name (car_topics.hpp).
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

namespace gpgstack::transport {

enum class MessageKind { WorldState, Plan, ParameterEstimates, VehicleParameters, Telemetry };

template <class T>
struct MessageTraits;

#define GPGSTACK_MESSAGE_TRAITS(Type, topic_name)                     \
  template <>                                                         \
  struct MessageTraits<messages::Type> {                              \
    static constexpr MessageKind kind = MessageKind::Type;            \
    static constexpr const char* type_name = "gpgstack::dds::" #Type; \
    static constexpr const char* default_topic = topic_name;          \
  };
GPGSTACK_MESSAGE_TRAITS(WorldState, "gpgstack/world_state")
GPGSTACK_MESSAGE_TRAITS(Plan, "gpgstack/plan")
GPGSTACK_MESSAGE_TRAITS(ParameterEstimates, "gpgstack/parameter_estimates")
GPGSTACK_MESSAGE_TRAITS(VehicleParameters, "gpgstack/vehicle_parameters")
GPGSTACK_MESSAGE_TRAITS(Telemetry, "gpgstack/telemetry")
#undef GPGSTACK_MESSAGE_TRAITS

}  // namespace gpgstack::transport
