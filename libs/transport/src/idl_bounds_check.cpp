// Build-time check that the IDL's bounds (idl/*.idl, as both generators emit
// them) are the domain's bounds (gpgstack/messages/limits.hpp): a change on one
// side only fails to compile here. transport_bounds_test checks that every
// sequence and string of the IDL uses one of these constants (none is unbounded).
#include "gpgstack/messages/limits.hpp"

#include "cyclone_idl/parameter_estimates.h"
#include "cyclone_idl/plan.h"
#include "cyclone_idl/telemetry.h"
#include "cyclone_idl/vehicle_parameters.h"
#include "cyclone_idl/world_state.h"
#include "fastdds_idl/parameter_estimates.h"
#include "fastdds_idl/plan.h"
#include "fastdds_idl/telemetry.h"
#include "fastdds_idl/vehicle_parameters.h"
#include "fastdds_idl/world_state.h"

#include <type_traits>

namespace gpgstack::transport {
namespace {

namespace l = messages::limits;
namespace gd = ::gpgstack::dds;

// Fast DDS (fastddsgen: C++ constants in gpgstack::dds).
static_assert(gd::WORLD_STATE_MAX_VEHICLES == l::kMaxVehicles);
static_assert(gd::PLAN_MAX_INPUTS == l::kMaxPlanInputs);
static_assert(gd::PLAN_MAX_PREDICTED_STATES == l::kMaxPredictedStates);
static_assert(gd::PLAN_MAX_PREDICTIONS == l::kMaxPlayers);
static_assert(gd::ESTIMATES_MAX_PARAMETERS == l::kMaxParameters);
static_assert(gd::ESTIMATES_MAX_LEARNED == l::kMaxParameters);
static_assert(gd::ESTIMATES_MAX_ESTIMATES == l::kMaxPlayers);
static_assert(gd::VEHICLE_MAX_COST_WEIGHTS == l::kMaxParameters);
static_assert(gd::TELEMETRY_MAX_SERVICE_NAME == l::kMaxServiceName);
static_assert(gd::TELEMETRY_MAX_FIGURE_NAME == l::kMaxFigureName);
static_assert(gd::TELEMETRY_MAX_FIGURES == l::kMaxFigures);

// Cyclone DDS (idlc: C macros).
static_assert(gpgstack_dds_WORLD_STATE_MAX_VEHICLES == l::kMaxVehicles);
static_assert(gpgstack_dds_PLAN_MAX_INPUTS == l::kMaxPlanInputs);
static_assert(gpgstack_dds_PLAN_MAX_PREDICTED_STATES == l::kMaxPredictedStates);
static_assert(gpgstack_dds_PLAN_MAX_PREDICTIONS == l::kMaxPlayers);
static_assert(gpgstack_dds_ESTIMATES_MAX_PARAMETERS == l::kMaxParameters);
static_assert(gpgstack_dds_ESTIMATES_MAX_LEARNED == l::kMaxParameters);
static_assert(gpgstack_dds_ESTIMATES_MAX_ESTIMATES == l::kMaxPlayers);
static_assert(gpgstack_dds_VEHICLE_MAX_COST_WEIGHTS == l::kMaxParameters);
static_assert(gpgstack_dds_TELEMETRY_MAX_SERVICE_NAME == l::kMaxServiceName);
static_assert(gpgstack_dds_TELEMETRY_MAX_FIGURE_NAME == l::kMaxFigureName);
static_assert(gpgstack_dds_TELEMETRY_MAX_FIGURES == l::kMaxFigures);
// The strings' bounds are literals in the IDL (fastddsgen 2.3 mis-generates a
// constant there): check the generated types themselves. Fast DDS: fixed_string<N>.
static_assert(std::remove_reference_t<decltype(gd::Telemetry().service())>::max_size ==
              l::kMaxServiceName);
static_assert(std::remove_reference_t<decltype(gd::Figure().name())>::max_size ==
              l::kMaxFigureName);
// Cyclone: char[N + 1], the bound plus the terminator.
static_assert(sizeof(gpgstack_dds_Telemetry::service) == l::kMaxServiceName + 1);
static_assert(sizeof(gpgstack_dds_Figure::name) == l::kMaxFigureName + 1);

}  // namespace
}  // namespace gpgstack::transport
