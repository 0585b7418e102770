#pragma once
// What makes a message well-formed. The transport checks every message at the
// edge, both before it writes one and after it receives one, and drops a bad one
// with this reason (counted and logged) instead of handing it on: a NaN state or a
// plan whose sizes do not match its horizon must never reach a solver.
//
// Each function returns an empty string for a valid message, else the first
// problem found, naming the field ("vehicles[2].px = nan is not finite").
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

#include <string>

namespace gpgstack::messages {

std::string validate(const WorldState& m);
std::string validate(const Plan& m);
std::string validate(const ParameterEstimates& m);
std::string validate(const VehicleParameters& m);
std::string validate(const Telemetry& m);

}  // namespace gpgstack::messages
