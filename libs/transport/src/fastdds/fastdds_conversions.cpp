#include "fastdds_conversions.hpp"

namespace gpgstack::transport::fastdds {

namespace gd = ::gpgstack::dds;
namespace m = messages;

// --- to Fast DDS ---------------------------------------------------------------

void to_fast(const m::WorldState& in, gd::WorldState& out) {
  out.cycle(in.cycle);
  out.stamp_ns(in.stamp_ns);
  auto& vs = out.vehicles();
  vs.resize(in.vehicles.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const m::VehicleState& a = in.vehicles[i];
    gd::VehicleState& b = vs[i];
    b.id(a.id);
    b.role(static_cast<gd::VehicleRole>(a.role));
    b.px(a.px);
    b.py(a.py);
    b.heading(a.heading);
    b.speed(a.speed);
    b.length(a.length);
    b.width(a.width);
    b.last_input() = a.last_input;
  }
}

void to_fast(const m::Plan& in, gd::Plan& out) {
  out.vehicle_id(in.vehicle_id);
  out.cycle(in.cycle);
  out.stamp_ns(in.stamp_ns);
  out.world_stamp_ns(in.world_stamp_ns);
  out.status(static_cast<gd::PlanStatus>(in.status));
  out.fallback_age(in.fallback_age);
  out.horizon(in.horizon);
  out.step_time(in.step_time);
  out.inputs() = in.inputs;
  auto& ps = out.predictions();
  ps.resize(in.predictions.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps[i].vehicle_id(in.predictions[i].vehicle_id);
    ps[i].states() = in.predictions[i].states;
    ps[i].parameter_source(static_cast<gd::ParameterSource>(in.predictions[i].parameter_source));
    ps[i].parameter_age_s(in.predictions[i].parameter_age_s);
  }
  gd::SolverFigures& s = out.solver();
  s.solve_time_ms(in.solver.solve_time_ms);
  s.outer_iterations(in.solver.outer_iterations);
  s.inner_iterations(in.solver.inner_iterations);
  s.stationarity(in.solver.stationarity);
  s.constraint_violation(in.solver.constraint_violation);
  s.objective(in.solver.objective);
  s.solver_status(in.solver.solver_status);
}

void to_fast(const m::ParameterEstimates& in, gd::ParameterEstimates& out) {
  out.estimator_id(in.estimator_id);
  out.cycle(in.cycle);
  out.stamp_ns(in.stamp_ns);
  out.world_stamp_ns(in.world_stamp_ns);
  auto& es = out.estimates();
  es.resize(in.estimates.size());
  for (std::size_t i = 0; i < es.size(); ++i) {
    es[i].vehicle_id(in.estimates[i].vehicle_id);
    es[i].parameters() = in.estimates[i].parameters;
    es[i].learned().assign(in.estimates[i].learned.begin(), in.estimates[i].learned.end());
  }
  gd::LearnerFigures& l = out.learner();
  l.solve_time_ms(in.learner.solve_time_ms);
  l.outer_iterations(in.learner.outer_iterations);
  l.inner_iterations(in.learner.inner_iterations);
  l.residual(in.learner.residual);
  l.solver_status(in.learner.solver_status);
}

void to_fast(const m::VehicleParameters& in, gd::VehicleParameters& out) {
  out.vehicle_id(in.vehicle_id);
  out.stamp_ns(in.stamp_ns);
  out.valid_until_ns(in.valid_until_ns);
  out.version(in.version);
  out.cost_weights() = in.cost_weights;
  out.collision_epsilon(in.collision_epsilon);
  out.road_margin(in.road_margin);
  gd::InputBounds& b = out.input_bounds();
  b.accel_min(in.input_bounds.accel_min);
  b.accel_max(in.input_bounds.accel_max);
  b.steer_min(in.input_bounds.steer_min);
  b.steer_max(in.input_bounds.steer_max);
  out.length(in.length);
  out.width(in.width);
}

void to_fast(const m::Telemetry& in, gd::Telemetry& out) {
  out.service(in.service);  // validated to fit the bound
  out.sequence_number(in.sequence_number);
  out.stamp_ns(in.stamp_ns);
  auto& fs = out.figures();
  fs.resize(in.figures.size());
  for (std::size_t i = 0; i < fs.size(); ++i) {
    fs[i].name(in.figures[i].name);
    fs[i].value(in.figures[i].value);
  }
}

// --- from Fast DDS ---------------------------------------------------------------

std::string from_fast(const gd::WorldState& in, m::WorldState& out) {
  out.cycle = in.cycle();
  out.stamp_ns = in.stamp_ns();
  out.vehicles.resize(in.vehicles().size());
  for (std::size_t i = 0; i < out.vehicles.size(); ++i) {
    const gd::VehicleState& a = in.vehicles()[i];
    m::VehicleState& b = out.vehicles[i];
    if (static_cast<std::uint32_t>(a.role()) > static_cast<std::uint32_t>(gd::ROLE_OBSTACLE))
      return "vehicles[" + std::to_string(i) +
             "].role = " + std::to_string(static_cast<std::uint32_t>(a.role())) +
             " is not a VehicleRole";
    b.id = a.id();
    b.role = static_cast<m::VehicleRole>(a.role());
    b.px = a.px();
    b.py = a.py();
    b.heading = a.heading();
    b.speed = a.speed();
    b.length = a.length();
    b.width = a.width();
    b.last_input = a.last_input();
  }
  return {};
}

std::string from_fast(const gd::Plan& in, m::Plan& out) {
  if (static_cast<std::uint32_t>(in.status()) > static_cast<std::uint32_t>(gd::PLAN_SAFE_STOP))
    return "status = " + std::to_string(static_cast<std::uint32_t>(in.status())) +
           " is not a PlanStatus";
  out.vehicle_id = in.vehicle_id();
  out.cycle = in.cycle();
  out.stamp_ns = in.stamp_ns();
  out.world_stamp_ns = in.world_stamp_ns();
  out.status = static_cast<m::PlanStatus>(in.status());
  out.fallback_age = in.fallback_age();
  out.horizon = in.horizon();
  out.step_time = in.step_time();
  out.inputs = in.inputs();
  out.predictions.resize(in.predictions().size());
  for (std::size_t i = 0; i < out.predictions.size(); ++i) {
    out.predictions[i].vehicle_id = in.predictions()[i].vehicle_id();
    out.predictions[i].states = in.predictions()[i].states();
    const auto source = static_cast<std::uint32_t>(in.predictions()[i].parameter_source());
    if (source > static_cast<std::uint32_t>(gd::PARAMETERS_SCENARIO_DEFAULT))
      return "predictions[" + std::to_string(i) + "].parameter_source = " + std::to_string(source) +
             " is not a ParameterSource";
    out.predictions[i].parameter_source = static_cast<m::ParameterSource>(source);
    out.predictions[i].parameter_age_s = in.predictions()[i].parameter_age_s();
  }
  const gd::SolverFigures& s = in.solver();
  out.solver = {s.solve_time_ms(), s.outer_iterations(),     s.inner_iterations(),
                s.stationarity(),  s.constraint_violation(), s.objective(),
                s.solver_status()};
  return {};
}

std::string from_fast(const gd::ParameterEstimates& in, m::ParameterEstimates& out) {
  out.estimator_id = in.estimator_id();
  out.cycle = in.cycle();
  out.stamp_ns = in.stamp_ns();
  out.world_stamp_ns = in.world_stamp_ns();
  out.estimates.resize(in.estimates().size());
  for (std::size_t i = 0; i < out.estimates.size(); ++i) {
    const gd::ParameterEstimate& a = in.estimates()[i];
    out.estimates[i].vehicle_id = a.vehicle_id();
    out.estimates[i].parameters = a.parameters();
    out.estimates[i].learned.assign(a.learned().begin(), a.learned().end());
  }
  const gd::LearnerFigures& l = in.learner();
  out.learner = {l.solve_time_ms(), l.outer_iterations(), l.inner_iterations(), l.residual(),
                 l.solver_status()};
  return {};
}

std::string from_fast(const gd::VehicleParameters& in, m::VehicleParameters& out) {
  out.vehicle_id = in.vehicle_id();
  out.stamp_ns = in.stamp_ns();
  out.valid_until_ns = in.valid_until_ns();
  out.version = in.version();
  out.cost_weights = in.cost_weights();
  out.collision_epsilon = in.collision_epsilon();
  out.road_margin = in.road_margin();
  const gd::InputBounds& b = in.input_bounds();
  out.input_bounds = {b.accel_min(), b.accel_max(), b.steer_min(), b.steer_max()};
  out.length = in.length();
  out.width = in.width();
  return {};
}

std::string from_fast(const gd::Telemetry& in, m::Telemetry& out) {
  out.service = in.service().to_string();
  out.sequence_number = in.sequence_number();
  out.stamp_ns = in.stamp_ns();
  out.figures.resize(in.figures().size());
  for (std::size_t i = 0; i < out.figures.size(); ++i) {
    out.figures[i].name = in.figures()[i].name().to_string();
    out.figures[i].value = in.figures()[i].value();
  }
  return {};
}

}  // namespace gpgstack::transport::fastdds
