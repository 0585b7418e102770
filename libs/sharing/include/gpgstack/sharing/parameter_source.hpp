#pragma once
// Where a player's parameters in a car's game come from: the plan message's
// enum (messages::ParameterSource), which plans and telemetry carry per player
// with the values' age.
#include "gpgstack/messages/plan.hpp"

namespace gpgstack::sharing {

using messages::ParameterSource;

}  // namespace gpgstack::sharing
