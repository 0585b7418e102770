#include "gpgstack/sharing/parameter_bounds.hpp"

#include "gpgstack/config/node.hpp"

#include <sstream>

namespace gpgstack::sharing {
namespace {

std::string outside(const std::string& what, double v, const Range& r) {
  std::ostringstream o;
  o << what << " = " << v << " is outside [" << r.min << ", " << r.max << "]";
  return o.str();
}

Range read_range(const config::Node& n) {
  const std::vector<config::Node> items = n.items(2, 2);
  Range r{items[0].number_in(-1e12, 1e12), items[1].number_in(-1e12, 1e12)};
  if (r.min > r.max) n.fail("the lower bound exceeds the upper one");
  return r;
}

}  // namespace

std::string ParameterBounds::check() const {
  for (const Range* r :
       {&cost_weight, &collision_epsilon, &road_margin, &acceleration, &steering, &length, &width})
    if (!(r->min <= r->max)) return "a range's lower bound exceeds its upper one";
  if (max_validity.count() <= 0) return "max_validity_ms must be positive";
  return {};
}

std::string ParameterBounds::violation(const messages::VehicleParameters& m) const {
  for (std::size_t i = 0; i < m.cost_weights.size(); ++i)
    if (!cost_weight.contains(m.cost_weights[i]))
      return outside("cost_weights[" + std::to_string(i) + "]", m.cost_weights[i], cost_weight);
  if (!collision_epsilon.contains(m.collision_epsilon))
    return outside("collision_epsilon", m.collision_epsilon, collision_epsilon);
  if (!road_margin.contains(m.road_margin))
    return outside("road_margin", m.road_margin, road_margin);
  const messages::InputBounds& b = m.input_bounds;
  if (!acceleration.contains(b.accel_min))
    return outside("input_bounds.accel_min", b.accel_min, acceleration);
  if (!acceleration.contains(b.accel_max))
    return outside("input_bounds.accel_max", b.accel_max, acceleration);
  if (!steering.contains(b.steer_min))
    return outside("input_bounds.steer_min", b.steer_min, steering);
  if (!steering.contains(b.steer_max))
    return outside("input_bounds.steer_max", b.steer_max, steering);
  if (!length.contains(m.length)) return outside("length", m.length, length);
  if (!width.contains(m.width)) return outside("width", m.width, width);
  const std::int64_t validity = m.valid_until_ns - m.stamp_ns;
  if (validity > std::chrono::nanoseconds(max_validity).count()) {
    std::ostringstream o;
    o << "a validity of " << static_cast<double>(validity) * 1e-9 << " s is longer than "
      << max_validity.count() << " ms";
    return o.str();
  }
  return {};
}

std::string ParameterBounds::violation(const messages::ParameterEstimates& m) const {
  for (std::size_t i = 0; i < m.estimates.size(); ++i) {
    const messages::ParameterEstimate& e = m.estimates[i];
    for (std::size_t j = 0; j < e.parameters.size(); ++j)
      if (!cost_weight.contains(e.parameters[j]))
        return outside("estimates[" + std::to_string(i) + "] (vehicle " +
                           std::to_string(e.vehicle_id) + "): parameters[" + std::to_string(j) +
                           "]",
                       e.parameters[j], cost_weight);
  }
  return {};
}

ParameterBounds load_parameter_bounds(const std::string& path) {
  const config::Document doc = config::Document::load(path);
  config::Map m = doc.root().map();
  ParameterBounds b;
  if (auto v = m.optional("cost_weight")) b.cost_weight = read_range(*v);
  if (auto v = m.optional("collision_epsilon")) b.collision_epsilon = read_range(*v);
  if (auto v = m.optional("road_margin")) b.road_margin = read_range(*v);
  if (auto v = m.optional("acceleration")) b.acceleration = read_range(*v);
  if (auto v = m.optional("steering")) b.steering = read_range(*v);
  if (auto v = m.optional("length")) b.length = read_range(*v);
  if (auto v = m.optional("width")) b.width = read_range(*v);
  if (auto v = m.optional("max_validity_ms"))
    b.max_validity = std::chrono::milliseconds(v->int_in(1, 3600000));
  if (auto v = m.optional("max_future_stamp_ms"))
    b.max_future_stamp = std::chrono::milliseconds(v->int_in(0, 3600000));
  m.finish();
  if (const std::string e = b.check(); !e.empty()) doc.root().fail(e);
  return b;
}

}  // namespace gpgstack::sharing
