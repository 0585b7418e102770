#pragma once
// One fully populated, valid message of each type, every field set to a value
// distinct from its default (and from the other fields), so that a round trip
// that drops or swaps a field shows up as a mismatch. `seed` varies the values.
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

namespace gpgstack::messages::samples {

inline WorldState world_state(int seed = 1) {
  WorldState m;
  m.cycle = 1000u + static_cast<unsigned>(seed);
  m.stamp_ns = 1'700'000'000'123'456'789LL + seed;
  const VehicleRole roles[] = {VehicleRole::Autonomous, VehicleRole::Human, VehicleRole::Human,
                               VehicleRole::Obstacle};
  for (int i = 0; i < 4; ++i) {
    VehicleState v;
    v.id = 10 * i + seed;
    v.role = roles[i];
    v.px = 3.25 * i + 0.5 + seed;
    v.py = -1.5 + i;
    v.heading = 0.01 * (i + 1);
    v.speed = 5.0 + 0.25 * i;
    v.length = 4.5 + 0.1 * i;
    v.width = 1.8 + 0.01 * i;
    v.last_input = {0.3 * (i + 1), -0.02 * (i + 1)};
    m.vehicles.push_back(v);
  }
  return m;
}

inline Plan plan(int seed = 1, int horizon = 15) {
  Plan m;
  m.vehicle_id = 7 + seed;
  m.cycle = 42u + static_cast<unsigned>(seed);
  m.stamp_ns = 2'000'000'001LL + seed;
  m.world_stamp_ns = 1'999'000'003LL + seed;
  m.status = PlanStatus::FallbackShifted;
  m.fallback_age = 2u + static_cast<unsigned>(seed);
  m.horizon = horizon;
  m.step_time = 0.2;
  for (int k = 0; k < 2 * horizon; ++k) m.inputs.push_back(0.01 * k - 0.1 + seed);
  for (int p = 0; p < 3; ++p) {
    PredictedTrajectory t;
    t.vehicle_id = p + 100;
    for (int k = 0; k < 4 * (horizon + 1); ++k) t.states.push_back(0.5 * k + p + 0.125 * seed);
    t.parameter_source = static_cast<ParameterSource>(p + 1);  // shared, learned, default
    t.parameter_age_s = 0.25 * p + seed;
    m.predictions.push_back(t);
  }
  m.solver = {1.75, 5, 123, 2.5e-4, 9.8e-3, 36.17, 1};
  return m;
}

inline ParameterEstimates parameter_estimates(int seed = 1) {
  ParameterEstimates m;
  m.estimator_id = 3 + seed;
  m.cycle = 77u + static_cast<unsigned>(seed);
  m.stamp_ns = 3'000'000'005LL + seed;
  m.world_stamp_ns = 2'999'000'007LL + seed;
  m.estimates.push_back({1, {1.0, 0.5, 0.02 * seed, 9.75, 0.125}, {2, 3}});
  m.estimates.push_back({2, {0.25, 4.0}, {1}});
  m.learner = {0.85, 3, 57, 0.0125, 1};
  return m;
}

inline VehicleParameters vehicle_parameters(int seed = 1) {
  VehicleParameters m;
  m.vehicle_id = 5 + seed;
  m.stamp_ns = 4'000'000'000LL + seed;
  m.valid_until_ns = 4'005'000'000LL + seed;
  m.version = 3 + static_cast<std::uint64_t>(seed);
  m.cost_weights = {1.0, 0.1 * seed, 2.5, 0.75};
  m.collision_epsilon = 1e-4;
  m.road_margin = 0.35;
  m.input_bounds = {-6.0, 3.5, -0.45, 0.5};
  m.length = 4.4;
  m.width = 1.9;
  return m;
}

inline Telemetry telemetry(int seed = 1) {
  Telemetry m;
  m.service = "planner";
  m.sequence_number = 900u + static_cast<unsigned>(seed);
  m.stamp_ns = 5'000'000'000LL + seed;
  m.figures = {{"solve_time_ms", 0.75 + seed},
               {"deadline_misses", 2.0},
               {"a_figure_name_exactly_48_characters_long_0123456", -1.5}};
  return m;
}

}  // namespace gpgstack::messages::samples
