#include "gpgstack/messages/describe.hpp"

#include <sstream>

namespace gpgstack::messages {

std::string describe(const WorldState& m) {
  std::ostringstream o;
  o << "world_state cycle " << m.cycle << " stamp " << m.stamp_ns << " ns, " << m.vehicles.size()
    << " vehicles:";
  for (const VehicleState& v : m.vehicles)
    o << " [" << v.id << ' ' << to_string(v.role) << " p=(" << v.px << ", " << v.py
      << ") psi=" << v.heading << " v=" << v.speed << ']';
  return o.str();
}

std::string describe(const Plan& m) {
  std::ostringstream o;
  o << "plan of vehicle " << m.vehicle_id << " cycle " << m.cycle << ' ' << to_string(m.status)
    << " N=" << m.horizon << " Ts=" << m.step_time << " u0=(";
  if (m.inputs.size() >= 2) o << m.inputs[0] << ", " << m.inputs[1];
  o << ") " << m.predictions.size() << " predictions, solve " << m.solver.solve_time_ms << " ms, "
    << m.solver.inner_iterations << " inner iterations";
  return o.str();
}

std::string describe(const ParameterEstimates& m) {
  std::ostringstream o;
  o << "estimates of vehicle " << m.estimator_id << " cycle " << m.cycle << ':';
  for (const ParameterEstimate& e : m.estimates) {
    o << " [vehicle " << e.vehicle_id;
    for (int j : e.learned)
      if (j >= 0 && static_cast<std::size_t>(j) < e.parameters.size())
        o << " theta" << j << '=' << e.parameters[static_cast<std::size_t>(j)];
    o << ']';
  }
  o << ", update " << m.learner.solve_time_ms << " ms";
  return o.str();
}

std::string describe(const VehicleParameters& m) {
  std::ostringstream o;
  o << "parameters of vehicle " << m.vehicle_id << " version " << m.version << ": "
    << m.cost_weights.size() << " cost weights, a in [" << m.input_bounds.accel_min << ", "
    << m.input_bounds.accel_max << "], delta in [" << m.input_bounds.steer_min << ", "
    << m.input_bounds.steer_max << "], " << m.length << " x " << m.width << " m, valid until "
    << m.valid_until_ns << " ns";
  return o.str();
}

std::string describe(const Telemetry& m) {
  std::ostringstream o;
  o << "telemetry of " << m.service << " #" << m.sequence_number << ':';
  for (const Figure& f : m.figures) o << ' ' << f.name << '=' << f.value;
  return o.str();
}

}  // namespace gpgstack::messages
