#include "gpgstack/messages/validation.hpp"

#include "gpgstack/messages/limits.hpp"

#include <cmath>
#include <sstream>
#include <string_view>

namespace gpgstack::messages {
namespace {

// The domain's bounds, which are also the IDL's (limits.hpp): both vendors refuse
// longer sequences and strings when they deserialize, these checks refuse them
// before a write and keep the two edges consistent.
using limits::kMaxFigures;
using limits::kMaxHorizon;
using limits::kMaxParameters;
using limits::kMaxPlayers;
using limits::kMaxVehicles;

std::string at(const char* field, std::size_t i) {
  return std::string(field) + "[" + std::to_string(i) + "]";
}

// A field of an array element, e.g. {"vehicles", 2, ".px"}: "vehicles[2].px".
struct Member {
  const char* array;
  std::size_t index;
  const char* member;
};

// Every message the transport writes or receives is validated, so the checks must
// cost next to nothing when they pass: a field's name is built only for the error
// message of a failed check (building it for every element made validating a Plan
// cost microseconds, mostly in malloc).
std::string field_name(const char* field) { return field; }
std::string field_name(const Member& field) { return at(field.array, field.index) + field.member; }

// The index of the first byte of `s` that is not part of well-formed UTF-8 (no
// overlong forms, no surrogates, nothing past U+10FFFF), or npos. Names must be
// text: a record file's strings are Protobuf strings, and a record whose string is
// not UTF-8 is written (with a log line) but not parsed back, so its reader stopped
// there and lost every record after it.
std::size_t first_non_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto lead = static_cast<unsigned char>(s[i]);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    // Continuation bytes that follow the lead byte, and the range of the first one
    // (the others are 0x80 … 0xBF): Unicode's table of well-formed sequences.
    std::size_t more = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
      more = 1;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      more = 2;
      if (lead == 0xE0) lo = 0xA0;  // overlong below U+0800
      if (lead == 0xED) hi = 0x9F;  // surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      more = 3;
      if (lead == 0xF0) lo = 0x90;  // overlong below U+10000
      if (lead == 0xF4) hi = 0x8F;  // past U+10FFFF
    } else {
      return i;
    }
    if (s.size() - i <= more) return i;
    for (std::size_t k = 1; k <= more; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
    }
    i += more + 1;
  }
  return std::string_view::npos;
}

// Whether element i's id was seen among elements 0 … i−1. Quadratic, but the
// sequences are short (≤ kMaxVehicles) and, unlike a set, it allocates nothing:
// every message is validated twice on its way through the transport.
template <class Seq, class Id>
bool id_seen_before(const Seq& seq, std::size_t i, Id id_of) {
  for (std::size_t j = 0; j < i; ++j)
    if (id_of(seq[j]) == id_of(seq[i])) return true;
  return false;
}

// Collects the first problem; later checks are skipped once one is found.
class Checker {
 public:
  bool ok() const { return error_.empty(); }
  std::string take() { return std::move(error_); }

  template <class... Parts>
  void fail(const Parts&... parts) {
    if (!ok()) return;
    std::ostringstream out;
    (out << ... << parts);
    error_ = out.str();
  }
  template <class Field>
  void finite(const Field& field, double v) {
    if (ok() && !std::isfinite(v)) fail(field_name(field), " = ", v, " is not finite");
  }
  template <class Field>
  void positive(const Field& field, double v) {
    if (ok() && !(std::isfinite(v) && v > 0))
      fail(field_name(field), " = ", v, " must be finite and > 0");
  }
  template <class Field>
  void non_negative(const Field& field, double v) {
    if (ok() && !(std::isfinite(v) && v >= 0))
      fail(field_name(field), " = ", v, " must be finite and >= 0");
  }
  /// Ids (vehicles, estimators) are non-negative: negative values are reserved.
  template <class Field>
  void id(const Field& field, int v) {
    if (ok() && v < 0) fail(field_name(field), " = ", v, " is negative: ids are >= 0");
  }
  template <class Field>
  void at_most(const Field& field, std::size_t size, std::size_t limit) {
    if (ok() && size > limit)
      fail(field_name(field), " has ", size, " entries, more than the limit ", limit);
  }
  template <class Field>
  void all_finite(const Field& field, const std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size() && ok(); ++i)
      if (!std::isfinite(v[i]))
        fail(field_name(field) + "[" + std::to_string(i) + "]", " = ", v[i], " is not finite");
  }

 private:
  std::string error_;
};

}  // namespace

std::string validate(const WorldState& m) {
  Checker c;
  if (m.stamp_ns < 0) c.fail("stamp_ns = ", m.stamp_ns, " is negative");
  c.at_most("vehicles", m.vehicles.size(), kMaxVehicles);
  for (std::size_t i = 0; i < m.vehicles.size() && c.ok(); ++i) {
    const VehicleState& v = m.vehicles[i];
    c.id(Member{"vehicles", i, ".id"}, v.id);
    if (c.ok() && id_seen_before(m.vehicles, i, [](const VehicleState& x) { return x.id; }))
      c.fail(at("vehicles", i), ".id = ", v.id, " appears twice");
    // As a plan's status: a cast integer from a peer or a file is no role.
    if (c.ok() && kVehicleRoleNames.name(v.role) == "invalid")
      c.fail(at("vehicles", i), ".role = ", static_cast<int>(v.role), " is not a VehicleRole");
    c.finite(Member{"vehicles", i, ".px"}, v.px);
    c.finite(Member{"vehicles", i, ".py"}, v.py);
    c.finite(Member{"vehicles", i, ".heading"}, v.heading);
    c.finite(Member{"vehicles", i, ".speed"}, v.speed);
    c.positive(Member{"vehicles", i, ".length"}, v.length);
    c.positive(Member{"vehicles", i, ".width"}, v.width);
    c.finite(Member{"vehicles", i, ".last_input[0]"}, v.last_input[0]);
    c.finite(Member{"vehicles", i, ".last_input[1]"}, v.last_input[1]);
  }
  return c.take();
}

std::string validate(const Plan& m) {
  Checker c;
  c.id("vehicle_id", m.vehicle_id);
  if (m.stamp_ns < 0) c.fail("stamp_ns = ", m.stamp_ns, " is negative");
  if (m.world_stamp_ns < 0) c.fail("world_stamp_ns = ", m.world_stamp_ns, " is negative");
  if (kPlanStatusNames.name(m.status) == "invalid")
    c.fail("status = ", static_cast<int>(m.status), " is not a PlanStatus");
  if (m.status == PlanStatus::Solved && m.fallback_age != 0)
    c.fail("fallback_age = ", m.fallback_age, " in a solved plan (must be 0)");
  if (m.horizon < 1 || m.horizon > kMaxHorizon)
    c.fail("horizon = ", m.horizon, " is out of range: must be in [1, ", kMaxHorizon, "]");
  c.positive("step_time", m.step_time);
  if (c.ok() && m.inputs.size() != 2 * static_cast<std::size_t>(m.horizon))
    c.fail("inputs has ", m.inputs.size(), " entries, horizon ", m.horizon, " needs ",
           2 * m.horizon);
  c.all_finite("inputs", m.inputs);
  c.at_most("predictions", m.predictions.size(), kMaxPlayers);
  const std::size_t states = 4 * (static_cast<std::size_t>(std::max(m.horizon, 0)) + 1);
  for (std::size_t i = 0; i < m.predictions.size() && c.ok(); ++i) {
    const PredictedTrajectory& p = m.predictions[i];
    c.id(Member{"predictions", i, ".vehicle_id"}, p.vehicle_id);
    if (c.ok() &&
        id_seen_before(m.predictions, i, [](const PredictedTrajectory& x) { return x.vehicle_id; }))
      c.fail(at("predictions", i), ".vehicle_id = ", p.vehicle_id, " appears twice");
    if (c.ok() && p.states.size() != states)
      c.fail(at("predictions", i), ".states has ", p.states.size(), " entries, horizon ", m.horizon,
             " needs ", states);
    c.all_finite(Member{"predictions", i, ".states"}, p.states);
    if (c.ok() && kParameterSourceNames.name(p.parameter_source) == "invalid")
      c.fail(at("predictions", i), ".parameter_source = ", static_cast<int>(p.parameter_source),
             " is not a ParameterSource");
    c.non_negative(Member{"predictions", i, ".parameter_age_s"}, p.parameter_age_s);
  }
  c.non_negative("solver.solve_time_ms", m.solver.solve_time_ms);
  if (m.solver.outer_iterations < 0) c.fail("solver.outer_iterations is negative");
  if (m.solver.inner_iterations < 0) c.fail("solver.inner_iterations is negative");
  // ε, δ and f may be +inf for a failed solve, never NaN.
  if (std::isnan(m.solver.stationarity)) c.fail("solver.stationarity is NaN");
  if (std::isnan(m.solver.constraint_violation)) c.fail("solver.constraint_violation is NaN");
  if (m.status == PlanStatus::Solved && std::isnan(m.solver.objective))
    c.fail("solver.objective is NaN in a solved plan");
  return c.take();
}

std::string validate(const ParameterEstimates& m) {
  Checker c;
  c.id("estimator_id", m.estimator_id);
  if (m.stamp_ns < 0) c.fail("stamp_ns = ", m.stamp_ns, " is negative");
  if (m.world_stamp_ns < 0) c.fail("world_stamp_ns = ", m.world_stamp_ns, " is negative");
  c.at_most("estimates", m.estimates.size(), kMaxPlayers);
  for (std::size_t i = 0; i < m.estimates.size() && c.ok(); ++i) {
    const ParameterEstimate& e = m.estimates[i];
    c.id(Member{"estimates", i, ".vehicle_id"}, e.vehicle_id);
    if (c.ok() &&
        id_seen_before(m.estimates, i, [](const ParameterEstimate& x) { return x.vehicle_id; }))
      c.fail(at("estimates", i), ".vehicle_id = ", e.vehicle_id, " appears twice");
    c.at_most(Member{"estimates", i, ".parameters"}, e.parameters.size(), kMaxParameters);
    c.all_finite(Member{"estimates", i, ".parameters"}, e.parameters);
    c.at_most(Member{"estimates", i, ".learned"}, e.learned.size(), e.parameters.size());
    for (std::size_t j = 0; j < e.learned.size() && c.ok(); ++j)
      if (e.learned[j] < 0 || static_cast<std::size_t>(e.learned[j]) >= e.parameters.size())
        c.fail(at("estimates", i), ".learned[", j, "] = ", e.learned[j], " is not an index into ",
               e.parameters.size(), " parameters");
  }
  c.non_negative("learner.solve_time_ms", m.learner.solve_time_ms);
  if (std::isnan(m.learner.residual)) c.fail("learner.residual is NaN");
  return c.take();
}

std::string validate(const VehicleParameters& m) {
  Checker c;
  c.id("vehicle_id", m.vehicle_id);
  if (m.stamp_ns < 0) c.fail("stamp_ns = ", m.stamp_ns, " is negative");
  if (m.valid_until_ns < m.stamp_ns)
    c.fail("valid_until_ns = ", m.valid_until_ns, " is before stamp_ns = ", m.stamp_ns);
  c.at_most("cost_weights", m.cost_weights.size(), kMaxParameters);
  for (std::size_t i = 0; i < m.cost_weights.size(); ++i)
    c.non_negative(Member{"cost_weights", i, ""}, m.cost_weights[i]);
  c.positive("collision_epsilon", m.collision_epsilon);
  c.non_negative("road_margin", m.road_margin);
  const InputBounds& b = m.input_bounds;
  c.finite("input_bounds.accel_min", b.accel_min);
  c.finite("input_bounds.accel_max", b.accel_max);
  c.finite("input_bounds.steer_min", b.steer_min);
  c.finite("input_bounds.steer_max", b.steer_max);
  if (c.ok() && b.accel_min > b.accel_max)
    c.fail("input_bounds.accel_min = ", b.accel_min, " exceeds accel_max = ", b.accel_max);
  if (c.ok() && b.steer_min > b.steer_max)
    c.fail("input_bounds.steer_min = ", b.steer_min, " exceeds steer_max = ", b.steer_max);
  c.positive("length", m.length);
  c.positive("width", m.width);
  return c.take();
}

std::string validate(const Telemetry& m) {
  Checker c;
  if (m.service.empty() || m.service.size() > kMaxServiceName)
    c.fail("service '", m.service, "' must have 1 to ", kMaxServiceName, " characters");
  if (const std::size_t bad = first_non_utf8(m.service); c.ok() && bad != std::string::npos)
    c.fail("service is not UTF-8 text (byte ", bad, " of ", m.service.size(), ")");
  if (m.stamp_ns < 0) c.fail("stamp_ns = ", m.stamp_ns, " is negative");
  c.at_most("figures", m.figures.size(), kMaxFigures);
  for (std::size_t i = 0; i < m.figures.size() && c.ok(); ++i) {
    const Figure& fig = m.figures[i];
    if (fig.name.empty() || fig.name.size() > kMaxFigureName)
      c.fail(at("figures", i), ".name '", fig.name, "' must have 1 to ", kMaxFigureName,
             " characters");
    if (const std::size_t bad = first_non_utf8(fig.name); c.ok() && bad != std::string::npos)
      c.fail(at("figures", i), ".name is not UTF-8 text (byte ", bad, " of ", fig.name.size(), ")");
    // A figure may be unknown (NaN would be ambiguous): use +inf for "none yet".
    if (c.ok() && std::isnan(fig.value)) c.fail(at("figures", i), ".value (", fig.name, ") is NaN");
  }
  return c.take();
}

}  // namespace gpgstack::messages
