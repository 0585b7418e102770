#include "proto_conversions.hpp"

#include <limits>
#include <string>
#include <type_traits>

namespace gpgstack::records {
namespace {

namespace m = messages;

template <class Repeated>
std::vector<typename Repeated::value_type> to_vector(const Repeated& r) {
  return {r.begin(), r.end()};
}

// An enum of the domain from its uint32 field. A number past the enum's underlying
// type (uint8) would wrap into it, 257 reading as 1: refused here, naming the field.
// One within it that names no value is left to messages::validate, which refuses
// it too.
template <class Enum>
std::string get_enum(std::uint32_t wire, Enum& out, const std::string& field, const char* type) {
  if (wire > std::numeric_limits<std::underlying_type_t<Enum>>::max())
    return field + " = " + std::to_string(wire) + " is not a " + type;
  out = static_cast<Enum>(wire);
  return {};
}

void put(const m::WorldState& a, proto::WorldState& b) {
  b.set_cycle(a.cycle);
  b.set_stamp_ns(a.stamp_ns);
  for (const m::VehicleState& v : a.vehicles) {
    proto::VehicleState* o = b.add_vehicles();
    o->set_id(v.id);
    o->set_role(static_cast<std::uint32_t>(v.role));
    o->set_px(v.px);
    o->set_py(v.py);
    o->set_heading(v.heading);
    o->set_speed(v.speed);
    o->set_length(v.length);
    o->set_width(v.width);
    for (double u : v.last_input) o->add_last_input(u);
  }
}

// Empty, or why the record cannot be a world state.
std::string get(const proto::WorldState& a, m::WorldState& b) {
  b.cycle = a.cycle();
  b.stamp_ns = a.stamp_ns();
  b.vehicles.clear();
  for (const proto::VehicleState& v : a.vehicles()) {
    if (v.last_input_size() != 2)
      return "vehicles[" + std::to_string(b.vehicles.size()) + "].last_input has " +
             std::to_string(v.last_input_size()) + " entries, 2 expected";
    m::VehicleState o;
    o.id = v.id();
    if (std::string why =
            get_enum(v.role(), o.role, "vehicles[" + std::to_string(b.vehicles.size()) + "].role",
                     "VehicleRole");
        !why.empty())
      return why;
    o.px = v.px();
    o.py = v.py();
    o.heading = v.heading();
    o.speed = v.speed();
    o.length = v.length();
    o.width = v.width();
    o.last_input = {v.last_input(0), v.last_input(1)};
    b.vehicles.push_back(o);
  }
  return {};
}

void put(const m::Plan& a, proto::Plan& b) {
  b.set_vehicle_id(a.vehicle_id);
  b.set_cycle(a.cycle);
  b.set_stamp_ns(a.stamp_ns);
  b.set_world_stamp_ns(a.world_stamp_ns);
  b.set_status(static_cast<std::uint32_t>(a.status));
  b.set_fallback_age(a.fallback_age);
  b.set_horizon(a.horizon);
  b.set_step_time(a.step_time);
  for (double u : a.inputs) b.add_inputs(u);
  for (const m::PredictedTrajectory& p : a.predictions) {
    proto::PredictedTrajectory* o = b.add_predictions();
    o->set_vehicle_id(p.vehicle_id);
    for (double x : p.states) o->add_states(x);
    o->set_parameter_source(static_cast<std::uint32_t>(p.parameter_source));
    o->set_parameter_age_s(p.parameter_age_s);
  }
  proto::SolverFigures* f = b.mutable_solver();
  f->set_solve_time_ms(a.solver.solve_time_ms);
  f->set_outer_iterations(a.solver.outer_iterations);
  f->set_inner_iterations(a.solver.inner_iterations);
  f->set_stationarity(a.solver.stationarity);
  f->set_constraint_violation(a.solver.constraint_violation);
  f->set_objective(a.solver.objective);
  f->set_solver_status(a.solver.solver_status);
}

std::string get(const proto::Plan& a, m::Plan& b) {
  b.vehicle_id = a.vehicle_id();
  b.cycle = a.cycle();
  b.stamp_ns = a.stamp_ns();
  b.world_stamp_ns = a.world_stamp_ns();
  if (std::string why = get_enum(a.status(), b.status, "status", "PlanStatus"); !why.empty())
    return why;
  b.fallback_age = a.fallback_age();
  b.horizon = a.horizon();
  b.step_time = a.step_time();
  b.inputs = to_vector(a.inputs());
  b.predictions.clear();
  for (const proto::PredictedTrajectory& p : a.predictions()) {
    m::PredictedTrajectory o{p.vehicle_id(), to_vector(p.states()), {}, p.parameter_age_s()};
    if (std::string why =
            get_enum(p.parameter_source(), o.parameter_source,
                     "predictions[" + std::to_string(b.predictions.size()) + "].parameter_source",
                     "ParameterSource");
        !why.empty())
      return why;
    b.predictions.push_back(std::move(o));
  }
  const proto::SolverFigures& f = a.solver();
  b.solver = {f.solve_time_ms(), f.outer_iterations(),     f.inner_iterations(),
              f.stationarity(),  f.constraint_violation(), f.objective(),
              f.solver_status()};
  return {};
}

void put(const m::ParameterEstimates& a, proto::ParameterEstimates& b) {
  b.set_estimator_id(a.estimator_id);
  b.set_cycle(a.cycle);
  b.set_stamp_ns(a.stamp_ns);
  b.set_world_stamp_ns(a.world_stamp_ns);
  for (const m::ParameterEstimate& e : a.estimates) {
    proto::ParameterEstimate* o = b.add_estimates();
    o->set_vehicle_id(e.vehicle_id);
    for (double p : e.parameters) o->add_parameters(p);
    for (int j : e.learned) o->add_learned(j);
  }
  proto::LearnerFigures* f = b.mutable_learner();
  f->set_solve_time_ms(a.learner.solve_time_ms);
  f->set_outer_iterations(a.learner.outer_iterations);
  f->set_inner_iterations(a.learner.inner_iterations);
  f->set_residual(a.learner.residual);
  f->set_solver_status(a.learner.solver_status);
}

void get(const proto::ParameterEstimates& a, m::ParameterEstimates& b) {
  b.estimator_id = a.estimator_id();
  b.cycle = a.cycle();
  b.stamp_ns = a.stamp_ns();
  b.world_stamp_ns = a.world_stamp_ns();
  b.estimates.clear();
  for (const proto::ParameterEstimate& e : a.estimates())
    b.estimates.push_back({e.vehicle_id(), to_vector(e.parameters()), to_vector(e.learned())});
  const proto::LearnerFigures& f = a.learner();
  b.learner = {f.solve_time_ms(), f.outer_iterations(), f.inner_iterations(), f.residual(),
               f.solver_status()};
}

void put(const m::VehicleParameters& a, proto::VehicleParameters& b) {
  b.set_vehicle_id(a.vehicle_id);
  b.set_stamp_ns(a.stamp_ns);
  b.set_valid_until_ns(a.valid_until_ns);
  b.set_version(a.version);
  for (double w : a.cost_weights) b.add_cost_weights(w);
  b.set_collision_epsilon(a.collision_epsilon);
  b.set_road_margin(a.road_margin);
  proto::InputBounds* u = b.mutable_input_bounds();
  u->set_accel_min(a.input_bounds.accel_min);
  u->set_accel_max(a.input_bounds.accel_max);
  u->set_steer_min(a.input_bounds.steer_min);
  u->set_steer_max(a.input_bounds.steer_max);
  b.set_length(a.length);
  b.set_width(a.width);
}

void get(const proto::VehicleParameters& a, m::VehicleParameters& b) {
  b.vehicle_id = a.vehicle_id();
  b.stamp_ns = a.stamp_ns();
  b.valid_until_ns = a.valid_until_ns();
  b.version = a.version();
  b.cost_weights = to_vector(a.cost_weights());
  b.collision_epsilon = a.collision_epsilon();
  b.road_margin = a.road_margin();
  const proto::InputBounds& u = a.input_bounds();
  b.input_bounds = {u.accel_min(), u.accel_max(), u.steer_min(), u.steer_max()};
  b.length = a.length();
  b.width = a.width();
}

void put(const m::Telemetry& a, proto::Telemetry& b) {
  b.set_service(a.service);
  b.set_sequence_number(a.sequence_number);
  b.set_stamp_ns(a.stamp_ns);
  for (const m::Figure& f : a.figures) {
    proto::Figure* o = b.add_figures();
    o->set_name(f.name);
    o->set_value(f.value);
  }
}

void get(const proto::Telemetry& a, m::Telemetry& b) {
  b.service = a.service();
  b.sequence_number = a.sequence_number();
  b.stamp_ns = a.stamp_ns();
  b.figures.clear();
  for (const proto::Figure& f : a.figures()) b.figures.push_back({f.name(), f.value()});
}

}  // namespace

void to_proto(const Message& message, proto::Record& out) {
  std::visit(
      [&](const auto& msg) {
        using T = std::decay_t<decltype(msg)>;
        if constexpr (std::is_same_v<T, m::WorldState>) put(msg, *out.mutable_world_state());
        if constexpr (std::is_same_v<T, m::Plan>) put(msg, *out.mutable_plan());
        if constexpr (std::is_same_v<T, m::ParameterEstimates>)
          put(msg, *out.mutable_parameter_estimates());
        if constexpr (std::is_same_v<T, m::VehicleParameters>)
          put(msg, *out.mutable_vehicle_parameters());
        if constexpr (std::is_same_v<T, m::Telemetry>) put(msg, *out.mutable_telemetry());
      },
      message);
}

std::string from_proto(const proto::Record& record, Message& out) {
  switch (record.message_case()) {
    case proto::Record::kWorldState: return get(record.world_state(), out.emplace<m::WorldState>());
    case proto::Record::kPlan: return get(record.plan(), out.emplace<m::Plan>());
    case proto::Record::kParameterEstimates:
      get(record.parameter_estimates(), out.emplace<m::ParameterEstimates>());
      return {};
    case proto::Record::kVehicleParameters:
      get(record.vehicle_parameters(), out.emplace<m::VehicleParameters>());
      return {};
    case proto::Record::kTelemetry: get(record.telemetry(), out.emplace<m::Telemetry>()); return {};
    case proto::Record::MESSAGE_NOT_SET: break;
  }
  return "the record holds no message";
}

}  // namespace gpgstack::records
