#pragma once
// Domain messages ↔ the C++ types fastddsgen generates from idl/. to_fast cannot
// fail (the message was validated); from_fast returns why a received sample
// cannot be represented (an enum value out of range), empty on success.
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

#include "fastdds_idl/parameter_estimatesPubSubTypes.h"
#include "fastdds_idl/planPubSubTypes.h"
#include "fastdds_idl/telemetryPubSubTypes.h"
#include "fastdds_idl/vehicle_parametersPubSubTypes.h"
#include "fastdds_idl/world_statePubSubTypes.h"

#include <string>

namespace gpgstack::transport::fastdds {

template <class T>
struct FastBinding;

#define GPGSTACK_FAST_BINDING(Type)                       \
  template <>                                             \
  struct FastBinding<messages::Type> {                    \
    using Sample = ::gpgstack::dds::Type;                 \
    using PubSubType = ::gpgstack::dds::Type##PubSubType; \
  };
GPGSTACK_FAST_BINDING(WorldState)
GPGSTACK_FAST_BINDING(Plan)
GPGSTACK_FAST_BINDING(ParameterEstimates)
GPGSTACK_FAST_BINDING(VehicleParameters)
GPGSTACK_FAST_BINDING(Telemetry)
#undef GPGSTACK_FAST_BINDING

void to_fast(const messages::WorldState& in, ::gpgstack::dds::WorldState& out);
void to_fast(const messages::Plan& in, ::gpgstack::dds::Plan& out);
void to_fast(const messages::ParameterEstimates& in, ::gpgstack::dds::ParameterEstimates& out);
void to_fast(const messages::VehicleParameters& in, ::gpgstack::dds::VehicleParameters& out);
void to_fast(const messages::Telemetry& in, ::gpgstack::dds::Telemetry& out);

std::string from_fast(const ::gpgstack::dds::WorldState& in, messages::WorldState& out);
std::string from_fast(const ::gpgstack::dds::Plan& in, messages::Plan& out);
std::string from_fast(const ::gpgstack::dds::ParameterEstimates& in,
                      messages::ParameterEstimates& out);
std::string from_fast(const ::gpgstack::dds::VehicleParameters& in,
                      messages::VehicleParameters& out);
std::string from_fast(const ::gpgstack::dds::Telemetry& in, messages::Telemetry& out);

}  // namespace gpgstack::transport::fastdds
