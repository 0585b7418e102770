// Fuzz target: message validation (messages::validate) and the conversions of
// libs/conversions, against the merging scenario's game (config/scenarios/merging.yaml,
// the tests' scenario).
//
// An input is one message. Its first byte picks the kind; the message starts as a
// valid one (for world states, plans and estimates the merging game's own, made by
// the conversions; for vehicle parameters and telemetry the sample messages), and
// the rest of the input (FuzzedDataProvider) edits it: numbers become NaN, ±inf,
// the largest double, a denormal, just past a tolerance or anything; ids and enum
// values anything; entries are dropped, repeated, swapped or added past the bounds,
// strings and sizes made too short or too long.
//
// Checks, for every message:
// - validate() names the field of the problem it finds ("vehicles[2].px = nan ...");
// - the conversions either convert or throw std::invalid_argument (their documented
//   error) and nothing else, and what they accept is what the message says: a world
//   state's game state is the message's, with the game's roles and sizes; applied
//   estimates are the message's values, and a refused one changes nothing; a shifted
//   plan keeps its sizes;
// and for a message validate() accepts:
// - every enum value is a named one (no cast integer passes);
// - a plan has a first input and can be shifted; a predicted state is found for every
//   prediction, clamped to the horizon.
#include "gpgstack/car/braking_plans.hpp"
#include "gpgstack/car/contingency.hpp"
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/messages/describe.hpp"
#include "gpgstack/messages/limits.hpp"
#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/solver/box.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using namespace gpgstack;
namespace m = gpgstack::messages;
namespace limits = gpgstack::messages::limits;

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_messages: %s\n", what.c_str());
  std::abort();
}

// --- the game and its valid messages ---------------------------------------------

struct Game {
  scenario::Scenario scenario;
  m::WorldState world;  // its initial states
  m::Plan plan;         // the autonomous car's plan at u = Π(0)
  m::ParameterEstimates estimates;
  std::vector<int> learned;  // what its learner estimates
};

Game make_game() {
  Game g;
  g.scenario =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
  const game::GameDefinition& def = g.scenario.game;
  const std::size_t nv = def.vehicles.size();
  g.world = conversions::to_world_state(
      def, {g.scenario.initial_states, std::vector<Eigen::Vector2d>(nv, Eigen::Vector2d::Zero())},
      7, 1'400'000'000);
  game::GpgProblem problem(def);
  problem.set_initial_states(g.scenario.initial_states);
  solver::Vec u(problem.dimensions().n);
  solver::project(problem.variable_bounds(), solver::Vec::Zero(u.size()), u);
  const int car = g.scenario.autonomous_player("red");
  g.plan.vehicle_id = car;
  g.plan.cycle = 7;
  g.plan.stamp_ns = 1'400'050'000;
  g.plan.world_stamp_ns = 1'400'000'000;
  g.plan.status = m::PlanStatus::Solved;
  solver::AlmStats stats;  // a solve that stopped where it started
  stats.objective = problem.eval_f(u);
  conversions::fill_plan(problem, car, u, stats, g.plan);
  if (g.scenario.learning) g.learned = g.scenario.learning->problem.learned;
  conversions::fill_estimates(def, def.parameter_values(), g.learned, g.estimates);
  g.estimates.estimator_id = car;
  for (const std::string& e : {m::validate(g.world), m::validate(g.plan), m::validate(g.estimates)})
    if (!e.empty()) broken("the base messages must be valid: " + e);
  return g;
}

const Game& the_game() {
  static const Game game = make_game();
  return game;
}

// --- edits -------------------------------------------------------------------------

double number(FuzzedDataProvider& in, double old) {
  switch (in.ConsumeIntegralInRange(0, 9)) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return std::numeric_limits<double>::max();
    case 4: return std::numeric_limits<double>::denorm_min();
    case 5: return -old;
    case 6: return 0.0;
    case 7: return old * (1 + 2e-6);  // past conversions' size tolerance (1e-6)
    case 8: return old + in.ConsumeFloatingPointInRange(-10.0, 10.0);
    default: return in.ConsumeFloatingPoint<double>();
  }
}

// Wrapping (C++20 converts modulo 2^n): off-by-one from the extremes too.
template <class Int>
Int integer(FuzzedDataProvider& in, Int old) {
  using Unsigned = std::make_unsigned_t<Int>;
  switch (in.ConsumeIntegralInRange(0, 4)) {
    case 0: return std::numeric_limits<Int>::min();
    case 1: return std::numeric_limits<Int>::max();
    case 2: return static_cast<Int>(static_cast<Unsigned>(old) - 1u);
    case 3: return static_cast<Int>(static_cast<Unsigned>(old) + 1u);
    default: return in.ConsumeIntegral<Int>();
  }
}

// Any value of the enum's underlying type: the named ones and the cast integers a
// peer (or a corrupted file) can send.
template <class Enum>
Enum enum_value(FuzzedDataProvider& in) {
  return static_cast<Enum>(in.ConsumeIntegral<std::underlying_type_t<Enum>>());
}

// One edit of a sequence: drop, repeat, swap or clear entries, or fill it up to its
// bound and one past it; nothing when it does not apply.
template <class T>
void edit_sequence(FuzzedDataProvider& in, std::vector<T>& v, std::size_t bound) {
  const std::size_t i = v.empty() ? 0 : in.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1);
  switch (in.ConsumeIntegralInRange(0, 4)) {
    case 0:
      if (!v.empty()) v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    case 1:
      if (!v.empty()) v.push_back(v[i]);
      break;
    case 2:
      if (!v.empty()) std::swap(v[i], v.back());
      break;
    case 3: v.clear(); break;
    default:
      if (!v.empty()) v.resize(bound + in.ConsumeIntegralInRange<std::size_t>(0, 1), v[i]);
      break;
  }
}

void edit_numbers(FuzzedDataProvider& in, std::vector<double>& v, std::size_t bound) {
  if (!v.empty() && in.ConsumeBool()) {
    double& x = v[in.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)];
    x = number(in, x);
  } else {
    edit_sequence(in, v, bound);
  }
}

template <class T>
T* pick(FuzzedDataProvider& in, std::vector<T>& v) {
  return v.empty() ? nullptr : &v[in.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)];
}

void edit(FuzzedDataProvider& in, m::WorldState& w) {
  m::VehicleState* v = pick(in, w.vehicles);
  switch (in.ConsumeIntegralInRange(0, 6)) {
    case 0: w.stamp_ns = integer(in, w.stamp_ns); break;
    case 1: w.cycle = integer(in, w.cycle); break;
    case 2: edit_sequence(in, w.vehicles, limits::kMaxVehicles); break;
    case 3:
      if (v) v->id = integer(in, v->id);
      break;
    case 4:
      if (v) v->role = enum_value<m::VehicleRole>(in);
      break;
    case 5:
      if (v) {
        double* fields[] = {&v->px,     &v->py,    &v->heading,       &v->speed,
                            &v->length, &v->width, &v->last_input[0], &v->last_input[1]};
        double* f = fields[in.ConsumeIntegralInRange<std::size_t>(0, std::size(fields) - 1)];
        *f = number(in, *f);
      }
      break;
    default:  // a vehicle of another size: from another scene
      if (v) std::swap(v->length, v->width);
      break;
  }
}

void edit(FuzzedDataProvider& in, m::Plan& p) {
  m::PredictedTrajectory* t = pick(in, p.predictions);
  const std::size_t stages =
      static_cast<std::size_t>(std::clamp(p.horizon, 0, limits::kMaxHorizon));
  switch (in.ConsumeIntegralInRange(0, 13)) {
    case 0: p.vehicle_id = integer(in, p.vehicle_id); break;
    case 1: p.stamp_ns = integer(in, p.stamp_ns); break;
    case 2: p.world_stamp_ns = integer(in, p.world_stamp_ns); break;
    case 3: p.status = enum_value<m::PlanStatus>(in); break;
    case 4: p.fallback_age = integer(in, p.fallback_age); break;
    case 5: p.horizon = integer(in, p.horizon); break;
    case 6: p.step_time = number(in, p.step_time); break;
    case 7: edit_numbers(in, p.inputs, limits::kMaxPlanInputs); break;
    case 8: edit_sequence(in, p.predictions, limits::kMaxPlayers); break;
    case 9:
      if (t) t->vehicle_id = integer(in, t->vehicle_id);
      break;
    case 10:
      if (t) edit_numbers(in, t->states, 4 * (stages + 1));
      break;
    case 11:
      if (t) {
        t->parameter_source = enum_value<m::ParameterSource>(in);
        t->parameter_age_s = number(in, t->parameter_age_s);
      }
      break;
    case 12: {  // a consistent plan of another horizon
      p.horizon = in.ConsumeIntegralInRange(1, limits::kMaxHorizon + 1);
      p.inputs.resize(2 * static_cast<std::size_t>(p.horizon), 0.0);
      for (m::PredictedTrajectory& pt : p.predictions)
        pt.states.resize(4 * (static_cast<std::size_t>(p.horizon) + 1), 1.0);
      break;
    }
    default: {
      m::SolverFigures& s = p.solver;
      double* fields[] = {&s.solve_time_ms, &s.stationarity, &s.constraint_violation, &s.objective};
      double* f = fields[in.ConsumeIntegralInRange<std::size_t>(0, std::size(fields) - 1)];
      *f = number(in, *f);
      s.outer_iterations = integer(in, s.outer_iterations);
      s.inner_iterations = integer(in, s.inner_iterations);
      break;
    }
  }
}

void edit(FuzzedDataProvider& in, m::ParameterEstimates& e) {
  m::ParameterEstimate* x = pick(in, e.estimates);
  switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0: e.estimator_id = integer(in, e.estimator_id); break;
    case 1: e.stamp_ns = integer(in, e.stamp_ns); break;
    case 2: e.world_stamp_ns = integer(in, e.world_stamp_ns); break;
    case 3: edit_sequence(in, e.estimates, limits::kMaxPlayers); break;
    case 4:
      if (x) x->vehicle_id = integer(in, x->vehicle_id);
      break;
    case 5:
      if (x) edit_numbers(in, x->parameters, limits::kMaxParameters);
      break;
    case 6:
      if (x && !x->learned.empty() && in.ConsumeBool())
        x->learned[in.ConsumeIntegralInRange<std::size_t>(0, x->learned.size() - 1)] =
            integer(in, x->learned.front());
      else if (x)
        edit_sequence(in, x->learned, limits::kMaxParameters);
      break;
    default:
      e.learner.solve_time_ms = number(in, e.learner.solve_time_ms);
      e.learner.residual = number(in, e.learner.residual);
      break;
  }
}

void edit(FuzzedDataProvider& in, m::VehicleParameters& v) {
  switch (in.ConsumeIntegralInRange(0, 5)) {
    case 0: v.vehicle_id = integer(in, v.vehicle_id); break;
    case 1: v.stamp_ns = integer(in, v.stamp_ns); break;
    case 2: v.valid_until_ns = integer(in, v.valid_until_ns); break;
    case 3: edit_numbers(in, v.cost_weights, limits::kMaxParameters); break;
    case 4: {
      m::InputBounds& b = v.input_bounds;
      double* fields[] = {&b.accel_min, &b.accel_max, &b.steer_min, &b.steer_max};
      double* f = fields[in.ConsumeIntegralInRange<std::size_t>(0, std::size(fields) - 1)];
      *f = number(in, *f);
      break;
    }
    default: {
      double* fields[] = {&v.collision_epsilon, &v.road_margin, &v.length, &v.width};
      double* f = fields[in.ConsumeIntegralInRange<std::size_t>(0, std::size(fields) - 1)];
      *f = number(in, *f);
      break;
    }
  }
}

void edit(FuzzedDataProvider& in, m::Telemetry& t) {
  m::Figure* f = pick(in, t.figures);
  switch (in.ConsumeIntegralInRange(0, 4)) {
    case 0: t.service = in.ConsumeRandomLengthString(limits::kMaxServiceName + 2); break;
    case 1: t.stamp_ns = integer(in, t.stamp_ns); break;
    case 2: edit_sequence(in, t.figures, limits::kMaxFigures); break;
    case 3:
      if (f) f->name = in.ConsumeRandomLengthString(limits::kMaxFigureName + 2);
      break;
    default:
      if (f) f->value = number(in, f->value);
      break;
  }
}

// --- checks ------------------------------------------------------------------------

// Equal, or both NaN (a copied NaN is the message's value).
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// The field an error starts with: its first word, up to '[', '.', ' ' or the end.
void expect_named(const std::string& error, std::initializer_list<std::string_view> fields,
                  const char* kind) {
  if (error.empty()) return;
  const std::string_view field = std::string_view(error).substr(0, error.find_first_of("[. "));
  if (std::find(fields.begin(), fields.end(), field) == fields.end())
    broken(std::string("validate(") + kind + ") names no field: " + error);
}

template <class Table, class Enum>
void expect_enum_named(const Table& table, Enum value, const std::string& what) {
  if (table.name(value) == "invalid")
    broken(what + " = " + std::to_string(static_cast<int>(value)) +
           " is no named value, yet the message validates");
}

void check(const m::WorldState& w, bool valid) {
  const game::GameDefinition& def = the_game().scenario.game;
  if (valid)
    for (std::size_t i = 0; i < w.vehicles.size(); ++i)
      expect_enum_named(m::kVehicleRoleNames, w.vehicles[i].role,
                        "vehicles[" + std::to_string(i) + "].role");
  conversions::GameState state;
  try {
    conversions::from_world_state(def, w, state);
  } catch (const std::invalid_argument&) {
    return;
  }
  // Accepted: every vehicle of the game once, with the game's role and size.
  if (w.vehicles.size() != def.vehicles.size())
    broken("a world state of " + std::to_string(w.vehicles.size()) +
           " vehicles converts to a game of " + std::to_string(def.vehicles.size()));
  for (const m::VehicleState& s : w.vehicles) {
    const auto v = static_cast<std::size_t>(s.id);
    const game::Vehicle& veh = def.vehicles.at(v);
    const double length = veh.shape.lr + veh.shape.lf;
    if (conversions::from_message(s.role) != veh.role)
      broken("vehicle " + std::to_string(s.id) + " converts with another role than the game's");
    if (!(std::abs(s.length - length) <= 1e-6 * length) ||
        !(std::abs(s.width - veh.shape.width) <= 1e-6 * veh.shape.width))
      broken("vehicle " + std::to_string(s.id) + " of size " + std::to_string(s.length) + " x " +
             std::to_string(s.width) + " converts as the game's '" + veh.name + "' of " +
             std::to_string(length) + " x " + std::to_string(veh.shape.width));
    if (state.states[v] != Eigen::Vector4d(s.px, s.py, s.heading, s.speed) ||
        state.last_inputs[v] != Eigen::Vector2d(s.last_input[0], s.last_input[1]))
      broken("vehicle " + std::to_string(s.id) + "'s state is not the message's");
  }
}

void check(const m::Plan& p, bool valid, FuzzedDataProvider& in) {
  if (valid) {
    expect_enum_named(m::kPlanStatusNames, p.status, "status");
    for (std::size_t i = 0; i < p.predictions.size(); ++i)
      expect_enum_named(m::kParameterSourceNames, p.predictions[i].parameter_source,
                        "predictions[" + std::to_string(i) + "].parameter_source");
  }
  try {
    const Eigen::Vector2d u0 = conversions::first_input(p);
    if (!same(u0[0], p.inputs[0]) || !same(u0[1], p.inputs[1]))
      broken("first_input is not the plan's");
  } catch (const std::invalid_argument& e) {
    if (valid) broken(std::string("first_input refuses a valid plan: ") + e.what());
  }
  m::Plan shifted = p;
  try {
    car::shift_plan(shifted);
    if (shifted.inputs.size() != p.inputs.size() ||
        shifted.predictions.size() != p.predictions.size() ||
        shifted.status != m::PlanStatus::FallbackShifted ||
        shifted.fallback_age != p.fallback_age + 1)
      broken("shift_plan changed a plan's sizes or did not mark it shifted");
  } catch (const std::invalid_argument& e) {
    if (valid) broken(std::string("shift_plan refuses a valid plan: ") + e.what());
  }
  const int steps = in.ConsumeIntegralInRange(-2, limits::kMaxHorizon + 2);
  for (const m::PredictedTrajectory& t : p.predictions) {
    Eigen::Vector4d x;
    const bool found = car::predicted_state(p, t.vehicle_id, steps, x);
    if (valid && !found)
      broken("no predicted state of a valid plan's vehicle " + std::to_string(t.vehicle_id));
    if (valid && found) {
      const auto k = static_cast<std::size_t>(std::clamp(steps, 0, p.horizon));
      if (x != Eigen::Vector4d(t.states[4 * k], t.states[4 * k + 1], t.states[4 * k + 2],
                               t.states[4 * k + 3]))
        broken("predicted_state is not the plan's state " + std::to_string(k));
    }
  }
}

void check(const m::ParameterEstimates& e, bool valid) {
  const game::GameDefinition& def = the_game().scenario.game;
  const std::vector<double> before = def.parameter_values();
  std::vector<double> theta = before;
  try {
    conversions::apply_estimates(def, e, theta);
  } catch (const std::invalid_argument&) {
    if (theta != before) broken("refused estimates changed θ");
    return;
  }
  if (!valid) return;  // repeated vehicles: the last one wins
  for (const m::ParameterEstimate& x : e.estimates) {
    std::size_t k = 0;
    for (std::size_t j = 0; j < def.parameters.size(); ++j)
      if (def.parameters[j].vehicle == x.vehicle_id && theta[j] != x.parameters.at(k++))
        broken("applied estimates are not the message's values");
  }
  m::ParameterEstimates again;
  conversions::fill_estimates(def, theta, the_game().learned, again);
  if (const std::string why = m::validate(again); !why.empty())
    broken("fill_estimates made an invalid message: " + why);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const Game& g = the_game();
  const int kind = in.ConsumeIntegralInRange(0, 4);
  const int edits = in.ConsumeIntegralInRange(0, 16);
  switch (kind) {
    case 0: {
      m::WorldState w = g.world;
      for (int i = 0; i < edits && in.remaining_bytes() > 0; ++i) edit(in, w);
      const std::string error = m::validate(w);
      expect_named(error, {"stamp_ns", "vehicles"}, "WorldState");
      m::describe(w);
      check(w, error.empty());
      break;
    }
    case 1: {
      m::Plan p = g.plan;
      for (int i = 0; i < edits && in.remaining_bytes() > 0; ++i) edit(in, p);
      const std::string error = m::validate(p);
      expect_named(error,
                   {"vehicle_id", "stamp_ns", "world_stamp_ns", "status", "fallback_age", "horizon",
                    "step_time", "inputs", "predictions", "solver"},
                   "Plan");
      m::describe(p);
      check(p, error.empty(), in);
      break;
    }
    case 2: {
      m::ParameterEstimates e = g.estimates;
      for (int i = 0; i < edits && in.remaining_bytes() > 0; ++i) edit(in, e);
      const std::string error = m::validate(e);
      expect_named(error, {"estimator_id", "stamp_ns", "world_stamp_ns", "estimates", "learner"},
                   "ParameterEstimates");
      m::describe(e);
      check(e, error.empty());
      break;
    }
    case 3: {
      m::VehicleParameters v = m::samples::vehicle_parameters();
      for (int i = 0; i < edits && in.remaining_bytes() > 0; ++i) edit(in, v);
      expect_named(m::validate(v),
                   {"vehicle_id", "stamp_ns", "valid_until_ns", "cost_weights", "collision_epsilon",
                    "road_margin", "input_bounds", "length", "width"},
                   "VehicleParameters");
      m::describe(v);
      break;
    }
    default: {
      m::Telemetry t = m::samples::telemetry();
      for (int i = 0; i < edits && in.remaining_bytes() > 0; ++i) edit(in, t);
      expect_named(m::validate(t), {"service", "stamp_ns", "figures"}, "Telemetry");
      m::describe(t);
      break;
    }
  }
  return 0;
}
