#pragma once
// The size bounds of every message, derived from the domain. They are the bounds
// of the IDL's `sequence<T, N>` and `string<N>` (idl/*.idl, through the IDL
// constants named in the comments), so that both vendors' deserializers refuse
// longer data before allocating it; validation (validation.cpp) enforces them on
// both edges, and the scenario reader is to refuse scenarios beyond them.
//
// The IDL and this header must agree: libs/transport/src/idl_bounds_check.cpp
// static_asserts every IDL constant of both vendors' generated code against these,
// and transport_bounds_test checks that no sequence or string in idl/ is unbounded.
//
// Changing a bound changes the wire type's maximum serialized size (both vendors'
// reader limits follow from it, see config/dds/README.md) but not its wire format:
// processes built with different bounds still interoperate within the smaller one.
#include <cstddef>

namespace gpgstack::messages::limits {

/// Road users in one world state (vehicles and obstacles perception reports).
/// The paper's merging scene has 4; a dense multi-lane scene around a vehicle
/// within perception range has a few dozen. 64 leaves room for that and keeps a
/// WorldState under 5 KB. IDL: WORLD_STATE_MAX_VEHICLES.
inline constexpr std::size_t kMaxVehicles = 64;

/// Players of one game (the vehicles a plan predicts, the humans a learner
/// estimates). The GPG's collision constraints grow with the square of the
/// players and its solve must fit a 200 ms planning cycle: the paper solves 2
/// players (plus 2 obstacles) in a few ms; 16 players is far beyond what runs in
/// real time today. IDL: PLAN_MAX_PREDICTIONS, ESTIMATES_MAX_ESTIMATES.
inline constexpr std::size_t kMaxPlayers = 16;

/// Planning horizon N (stages). The paper uses N = 15 at Ts = 0.2 s (3 s); the
/// evaluation benchmark goes to N = 60; 100 stages are 20 s at 0.2 s, longer than
/// any prediction worth making in traffic. Plan::horizon must be in [1, kMaxHorizon].
inline constexpr int kMaxHorizon = 100;

/// Inputs per stage of the planning vehicle (a, δ for the kinematic bicycle; the
/// double integrator has 1 but is never the planning vehicle).
inline constexpr std::size_t kInputsPerStage = 2;
/// States per stage of a predicted trajectory (px, py, heading, speed).
inline constexpr std::size_t kStatesPerStage = 4;
/// Plan::inputs: N × 2. IDL: PLAN_MAX_INPUTS.
inline constexpr std::size_t kMaxPlanInputs = kInputsPerStage * kMaxHorizon;
/// PredictedTrajectory::states: (N + 1) × 4. IDL: PLAN_MAX_PREDICTED_STATES.
inline constexpr std::size_t kMaxPredictedStates = kStatesPerStage * (kMaxHorizon + 1);

/// Cost parameters θ of one player (ParameterEstimate::parameters,
/// VehicleParameters::cost_weights); the indices of the learned ones are at most
/// as many. The merging scenario has 2 or 3 per vehicle, one weight per cost term;
/// 32 allows every cost term of the game library several times over.
/// IDL: ESTIMATES_MAX_PARAMETERS, ESTIMATES_MAX_LEARNED, VEHICLE_MAX_COST_WEIGHTS.
inline constexpr std::size_t kMaxParameters = 32;

/// Figures of one telemetry message. A service publishes a dozen (solve time,
/// iterations, deadline misses, latencies, …); 64 leaves room for per-player
/// figures. IDL: TELEMETRY_MAX_FIGURES.
inline constexpr std::size_t kMaxFigures = 64;

/// Characters of Telemetry::service, a service's name ("planner-red"): 32 as
/// before. IDL: TELEMETRY_MAX_SERVICE_NAME.
inline constexpr std::size_t kMaxServiceName = 32;
/// Characters of Figure::name, a figure's snake_case name, e.g.
/// "solve_time_ms_p99_player_12": 48 as before. IDL: TELEMETRY_MAX_FIGURE_NAME.
inline constexpr std::size_t kMaxFigureName = 48;

}  // namespace gpgstack::messages::limits
