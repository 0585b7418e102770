#include "cyclone_conversions.hpp"

#include <cstring>

namespace gpgstack::transport::cyclonedds {

namespace m = messages;

namespace {

// A sequence that borrows the vector's storage for one dds_write.
template <class Seq, class V>
void borrow(Seq& seq, const std::vector<V>& v) {
  seq._maximum = seq._length = static_cast<std::uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : const_cast<V*>(v.data());
  seq._release = false;
}

template <class Seq, class V>
void borrow_as(Seq& seq, std::vector<V>& scratch) {
  seq._maximum = seq._length = static_cast<std::uint32_t>(scratch.size());
  seq._buffer = scratch.empty() ? nullptr : scratch.data();
  seq._release = false;
}

// Copies a received sequence; false when it claims entries it does not have.
template <class Seq, class V>
bool copy(const Seq& seq, std::vector<V>& out) {
  if (seq._length > 0 && seq._buffer == nullptr) return false;
  out.assign(seq._buffer, seq._buffer + seq._length);
  return true;
}

template <std::size_t N>
bool copy_string(const char (&buffer)[N], std::string& out) {
  const std::size_t len = strnlen(buffer, N);
  if (len == N) return false;
  out.assign(buffer, len);
  return true;
}

template <std::size_t N>
void store_string(const std::string& in, char (&buffer)[N]) {
  const std::size_t len = std::min(in.size(), N - 1);  // validated to fit
  std::memcpy(buffer, in.data(), len);
  buffer[len] = '\0';
}

std::string bad_sequence(const std::string& field) { return field + " has a length but no data"; }

}  // namespace

// --- outbound ------------------------------------------------------------------

const gpgstack_dds_WorldState& CycloneOutbound<m::WorldState>::fill(const m::WorldState& in) {
  sample_.cycle = in.cycle;
  sample_.stamp_ns = in.stamp_ns;
  vehicles_.resize(in.vehicles.size());
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    const m::VehicleState& a = in.vehicles[i];
    gpgstack_dds_VehicleState& b = vehicles_[i];
    b.id = a.id;
    b.role = static_cast<gpgstack_dds_VehicleRole>(a.role);
    b.px = a.px;
    b.py = a.py;
    b.heading = a.heading;
    b.speed = a.speed;
    b.length = a.length;
    b.width = a.width;
    b.last_input[0] = a.last_input[0];
    b.last_input[1] = a.last_input[1];
  }
  borrow_as(sample_.vehicles, vehicles_);
  return sample_;
}

const gpgstack_dds_Plan& CycloneOutbound<m::Plan>::fill(const m::Plan& in) {
  sample_.vehicle_id = in.vehicle_id;
  sample_.cycle = in.cycle;
  sample_.stamp_ns = in.stamp_ns;
  sample_.world_stamp_ns = in.world_stamp_ns;
  sample_.status = static_cast<gpgstack_dds_PlanStatus>(in.status);
  sample_.fallback_age = in.fallback_age;
  sample_.horizon = in.horizon;
  sample_.step_time = in.step_time;
  borrow(sample_.inputs, in.inputs);
  predictions_.resize(in.predictions.size());
  for (std::size_t i = 0; i < predictions_.size(); ++i) {
    predictions_[i].vehicle_id = in.predictions[i].vehicle_id;
    borrow(predictions_[i].states, in.predictions[i].states);
    predictions_[i].parameter_source =
        static_cast<gpgstack_dds_ParameterSource>(in.predictions[i].parameter_source);
    predictions_[i].parameter_age_s = in.predictions[i].parameter_age_s;
  }
  borrow_as(sample_.predictions, predictions_);
  sample_.solver.solve_time_ms = in.solver.solve_time_ms;
  sample_.solver.outer_iterations = in.solver.outer_iterations;
  sample_.solver.inner_iterations = in.solver.inner_iterations;
  sample_.solver.stationarity = in.solver.stationarity;
  sample_.solver.constraint_violation = in.solver.constraint_violation;
  sample_.solver.objective = in.solver.objective;
  sample_.solver.solver_status = in.solver.solver_status;
  return sample_;
}

const gpgstack_dds_ParameterEstimates& CycloneOutbound<m::ParameterEstimates>::fill(
    const m::ParameterEstimates& in) {
  sample_.estimator_id = in.estimator_id;
  sample_.cycle = in.cycle;
  sample_.stamp_ns = in.stamp_ns;
  sample_.world_stamp_ns = in.world_stamp_ns;
  estimates_.resize(in.estimates.size());
  for (std::size_t i = 0; i < estimates_.size(); ++i) {
    estimates_[i].vehicle_id = in.estimates[i].vehicle_id;
    borrow(estimates_[i].parameters, in.estimates[i].parameters);
    static_assert(sizeof(int) == sizeof(std::int32_t));
    borrow(estimates_[i].learned, in.estimates[i].learned);
  }
  borrow_as(sample_.estimates, estimates_);
  sample_.learner.solve_time_ms = in.learner.solve_time_ms;
  sample_.learner.outer_iterations = in.learner.outer_iterations;
  sample_.learner.inner_iterations = in.learner.inner_iterations;
  sample_.learner.residual = in.learner.residual;
  sample_.learner.solver_status = in.learner.solver_status;
  return sample_;
}

const gpgstack_dds_VehicleParameters& CycloneOutbound<m::VehicleParameters>::fill(
    const m::VehicleParameters& in) {
  sample_.vehicle_id = in.vehicle_id;
  sample_.stamp_ns = in.stamp_ns;
  sample_.valid_until_ns = in.valid_until_ns;
  sample_.version = in.version;
  borrow(sample_.cost_weights, in.cost_weights);
  sample_.collision_epsilon = in.collision_epsilon;
  sample_.road_margin = in.road_margin;
  sample_.input_bounds.accel_min = in.input_bounds.accel_min;
  sample_.input_bounds.accel_max = in.input_bounds.accel_max;
  sample_.input_bounds.steer_min = in.input_bounds.steer_min;
  sample_.input_bounds.steer_max = in.input_bounds.steer_max;
  sample_.length = in.length;
  sample_.width = in.width;
  return sample_;
}

const gpgstack_dds_Telemetry& CycloneOutbound<m::Telemetry>::fill(const m::Telemetry& in) {
  store_string(in.service, sample_.service);
  sample_.sequence_number = in.sequence_number;
  sample_.stamp_ns = in.stamp_ns;
  figures_.resize(in.figures.size());
  for (std::size_t i = 0; i < figures_.size(); ++i) {
    store_string(in.figures[i].name, figures_[i].name);
    figures_[i].value = in.figures[i].value;
  }
  borrow_as(sample_.figures, figures_);
  return sample_;
}

// --- inbound -------------------------------------------------------------------

std::string from_cyclone(const gpgstack_dds_WorldState& in, m::WorldState& out) {
  out.cycle = in.cycle;
  out.stamp_ns = in.stamp_ns;
  if (in.vehicles._length > 0 && in.vehicles._buffer == nullptr) return bad_sequence("vehicles");
  out.vehicles.resize(in.vehicles._length);
  for (std::size_t i = 0; i < out.vehicles.size(); ++i) {
    const gpgstack_dds_VehicleState& a = in.vehicles._buffer[i];
    m::VehicleState& b = out.vehicles[i];
    const auto role = static_cast<std::uint32_t>(a.role);
    if (role > static_cast<std::uint32_t>(gpgstack_dds_ROLE_OBSTACLE))
      return "vehicles[" + std::to_string(i) + "].role = " + std::to_string(role) +
             " is not a VehicleRole";
    b.id = a.id;
    b.role = static_cast<m::VehicleRole>(role);
    b.px = a.px;
    b.py = a.py;
    b.heading = a.heading;
    b.speed = a.speed;
    b.length = a.length;
    b.width = a.width;
    b.last_input = {a.last_input[0], a.last_input[1]};
  }
  return {};
}

std::string from_cyclone(const gpgstack_dds_Plan& in, m::Plan& out) {
  const auto status = static_cast<std::uint32_t>(in.status);
  if (status > static_cast<std::uint32_t>(gpgstack_dds_PLAN_SAFE_STOP))
    return "status = " + std::to_string(status) + " is not a PlanStatus";
  out.vehicle_id = in.vehicle_id;
  out.cycle = in.cycle;
  out.stamp_ns = in.stamp_ns;
  out.world_stamp_ns = in.world_stamp_ns;
  out.status = static_cast<m::PlanStatus>(status);
  out.fallback_age = in.fallback_age;
  out.horizon = in.horizon;
  out.step_time = in.step_time;
  if (!copy(in.inputs, out.inputs)) return bad_sequence("inputs");
  if (in.predictions._length > 0 && in.predictions._buffer == nullptr)
    return bad_sequence("predictions");
  out.predictions.resize(in.predictions._length);
  for (std::size_t i = 0; i < out.predictions.size(); ++i) {
    out.predictions[i].vehicle_id = in.predictions._buffer[i].vehicle_id;
    if (!copy(in.predictions._buffer[i].states, out.predictions[i].states))
      return bad_sequence("predictions[" + std::to_string(i) + "].states");
    const auto source = static_cast<std::uint32_t>(in.predictions._buffer[i].parameter_source);
    if (source > static_cast<std::uint32_t>(gpgstack_dds_PARAMETERS_SCENARIO_DEFAULT))
      return "predictions[" + std::to_string(i) + "].parameter_source = " + std::to_string(source) +
             " is not a ParameterSource";
    out.predictions[i].parameter_source = static_cast<m::ParameterSource>(source);
    out.predictions[i].parameter_age_s = in.predictions._buffer[i].parameter_age_s;
  }
  const gpgstack_dds_SolverFigures& s = in.solver;
  out.solver = {s.solve_time_ms,        s.outer_iterations, s.inner_iterations, s.stationarity,
                s.constraint_violation, s.objective,        s.solver_status};
  return {};
}

std::string from_cyclone(const gpgstack_dds_ParameterEstimates& in, m::ParameterEstimates& out) {
  out.estimator_id = in.estimator_id;
  out.cycle = in.cycle;
  out.stamp_ns = in.stamp_ns;
  out.world_stamp_ns = in.world_stamp_ns;
  if (in.estimates._length > 0 && in.estimates._buffer == nullptr) return bad_sequence("estimates");
  out.estimates.resize(in.estimates._length);
  for (std::size_t i = 0; i < out.estimates.size(); ++i) {
    const gpgstack_dds_ParameterEstimate& a = in.estimates._buffer[i];
    out.estimates[i].vehicle_id = a.vehicle_id;
    if (!copy(a.parameters, out.estimates[i].parameters) ||
        !copy(a.learned, out.estimates[i].learned))
      return bad_sequence("estimates[" + std::to_string(i) + "]");
  }
  const gpgstack_dds_LearnerFigures& l = in.learner;
  out.learner = {l.solve_time_ms, l.outer_iterations, l.inner_iterations, l.residual,
                 l.solver_status};
  return {};
}

std::string from_cyclone(const gpgstack_dds_VehicleParameters& in, m::VehicleParameters& out) {
  out.vehicle_id = in.vehicle_id;
  out.stamp_ns = in.stamp_ns;
  out.valid_until_ns = in.valid_until_ns;
  out.version = in.version;
  if (!copy(in.cost_weights, out.cost_weights)) return bad_sequence("cost_weights");
  out.collision_epsilon = in.collision_epsilon;
  out.road_margin = in.road_margin;
  const gpgstack_dds_InputBounds& b = in.input_bounds;
  out.input_bounds = {b.accel_min, b.accel_max, b.steer_min, b.steer_max};
  out.length = in.length;
  out.width = in.width;
  return {};
}

std::string from_cyclone(const gpgstack_dds_Telemetry& in, m::Telemetry& out) {
  if (!copy_string(in.service, out.service)) return "service is not a terminated string";
  out.sequence_number = in.sequence_number;
  out.stamp_ns = in.stamp_ns;
  if (in.figures._length > 0 && in.figures._buffer == nullptr) return bad_sequence("figures");
  out.figures.resize(in.figures._length);
  for (std::size_t i = 0; i < out.figures.size(); ++i) {
    if (!copy_string(in.figures._buffer[i].name, out.figures[i].name))
      return "figures[" + std::to_string(i) + "].name is not a terminated string";
    out.figures[i].value = in.figures._buffer[i].value;
  }
  return {};
}

}  // namespace gpgstack::transport::cyclonedds
