#pragma once
// One-line human-readable summaries of messages, for logs and debugging tools.
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

#include <string>

namespace gpgstack::messages {

std::string describe(const WorldState& m);
std::string describe(const Plan& m);
std::string describe(const ParameterEstimates& m);
std::string describe(const VehicleParameters& m);
std::string describe(const Telemetry& m);

}  // namespace gpgstack::messages
