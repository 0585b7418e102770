#include "gpgstack/game/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace gpgstack::game {

namespace {

// Reads nodes with errors that say where: "<origin>:<line>: <key>: <problem>".
class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    std::ostringstream msg;
    msg << origin_;
    if (node.IsDefined() && node.Mark().line >= 0) msg << ':' << node.Mark().line + 1;
    msg << ": " << key << ": " << what;
    throw ScenarioError(msg.str());
  }

  YAML::Node require(const YAML::Node& parent, const std::string& key,
                     const std::string& path) const {
    if (!parent.IsMap()) fail(parent, path, "expected a mapping");
    YAML::Node node = parent[key];
    if (!node.IsDefined()) fail(parent, path + "." + key, "missing");
    return node;
  }

  double number(const YAML::Node& node, const std::string& key) const {
    try {
      const double v = node.as<double>();
      if (!std::isfinite(v)) fail(node, key, "must be finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(node, key, "expected a number");
    }
  }

  double number_in(const YAML::Node& node, const std::string& key, double lo, double hi) const {
    const double v = number(node, key);
    if (v < lo || v > hi) {
      std::ostringstream msg;
      msg << v << " is out of range [" << lo << ", " << hi << "]";
      fail(node, key, msg.str());
    }
    return v;
  }

  int integer_in(const YAML::Node& node, const std::string& key, int lo, int hi) const {
    const double v = number_in(node, key, lo, hi);
    if (v != std::floor(v)) fail(node, key, "expected an integer");
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a string");
    return node.as<std::string>();
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(node, key, "expected true or false");
    }
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key,
                              std::size_t count) const {
    if (!node.IsSequence() || node.size() != count)
      fail(node, key, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i)
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  template <class T>
  T optional(const YAML::Node& parent, const std::string& key, T fallback,
             T (Reader::*read)(const YAML::Node&, const std::string&) const,
             const std::string& path) const {
    const YAML::Node node = parent[key];
    return node.IsDefined() ? (this->*read)(node, path + "." + key) : fallback;
  }

 private:
  std::string origin_;
};

struct Parser {
  Reader r;
  Scenario s;
  std::map<int, YAML::Node> vehicle_nodes;

  int vehicle_named(const YAML::Node& node, const std::string& key) const {
    const std::string name = r.text(node, key);
    const int v = s.game.vehicle_index(name);
    if (v < 0) r.fail(node, key, "unknown vehicle '" + name + "'");
    return v;
  }

  Weight weight(const YAML::Node& term, int owner, const std::string& path) const {
    const YAML::Node w = term["weight"];
    if (!w.IsDefined()) return {};
    if (w.IsScalar()) {
      const int idx = s.game.parameter_index(owner, w.as<std::string>());
      if (idx >= 0) return {idx, 1.0};
      try {
        return {-1, w.as<double>()};
      } catch (const YAML::Exception&) {
      }
    }
    r.fail(w, path + ".weight",
           "expected a number or the name of a parameter of '" + s.game.vehicles[owner].name + "'");
  }

  CostTerm cost_term(const YAML::Node& t, int owner, const std::string& path) const {
    const std::string type = r.text(r.require(t, "type", path), path + ".type");
    const Weight w = weight(t, owner, path);
    if (type == "lane")
      return LaneCost{owner, r.number(r.require(t, "lane_y", path), path + ".lane_y"), w};
    if (type == "input") {
      const int nu = input_size(s.game.vehicles[owner].dynamics);
      if (nu == 0) r.fail(t, path, "vehicle has no inputs");
      return InputCost{owner, r.integer_in(r.require(t, "input", path), path + ".input", 0, nu - 1),
                       w};
    }
    if (type == "headway")
      return HeadwayCost{owner, vehicle_named(r.require(t, "leader", path), path + ".leader"),
                         r.number(r.require(t, "desired_gap", path), path + ".desired_gap"), w};
    if (type == "proximity") {
      ProximityCost c;
      if (t["between"].IsDefined()) {
        const YAML::Node b = t["between"];
        if (!b.IsSequence() || b.size() != 2)
          r.fail(b, path + ".between", "expected two vehicle names");
        c.a = vehicle_named(b[0], path + ".between[0]");
        c.b = vehicle_named(b[1], path + ".between[1]");
      } else {
        c.a = owner;
        c.b = vehicle_named(r.require(t, "other", path), path + ".other");
      }
      if (c.a < 0 || c.a == c.b) r.fail(t, path, "a proximity cost needs two different vehicles");
      c.kappa = r.number(r.require(t, "kappa", path), path + ".kappa");
      c.sigma_x = r.number_in(r.require(t, "sigma_x", path), path + ".sigma_x", 1e-9, 1e9);
      c.sigma_y = r.number_in(r.require(t, "sigma_y", path), path + ".sigma_y", 1e-9, 1e9);
      c.weight = w;
      return c;
    }
    r.fail(t["type"], path + ".type",
           "unknown cost type '" + type + "': expected lane, input, headway or proximity");
  }

  void vehicles(const YAML::Node& list) {
    if (!list.IsSequence() || list.size() == 0) r.fail(list, "vehicles", "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = "vehicles[" + std::to_string(i) + "]";
      const YAML::Node n = list[i];
      Vehicle v;
      v.name = r.text(r.require(n, "name", path), path + ".name");
      if (s.game.vehicle_index(v.name) >= 0) r.fail(n["name"], path + ".name", "duplicate name");
      const std::string role = r.text(r.require(n, "role", path), path + ".role");
      if (role == "autonomous") v.role = VehicleRole::Autonomous;
      else if (role == "human") v.role = VehicleRole::Human;
      else if (role == "obstacle") v.role = VehicleRole::Obstacle;
      else r.fail(n["role"], path + ".role", "expected autonomous, human or obstacle");
      try {
        v.dynamics = parse_dynamics_model(r.text(r.require(n, "dynamics", path), path + ".dynamics"));
      } catch (const std::invalid_argument& e) {
        r.fail(n["dynamics"], path + ".dynamics", e.what());
      }
      const YAML::Node shape = r.require(n, "shape", path);
      v.shape.lr = r.number_in(r.require(shape, "lr", path + ".shape"), path + ".shape.lr", 1e-3, 100);
      v.shape.lf = r.number_in(r.require(shape, "lf", path + ".shape"), path + ".shape.lf", 1e-3, 100);
      v.shape.width =
          r.number_in(r.require(shape, "width", path + ".shape"), path + ".shape.width", 1e-3, 100);
      v.dynamics_parameters.lr = v.shape.lr;
      v.dynamics_parameters.lf = v.shape.lf;
      v.dynamics_parameters.friction =
          r.optional<double>(n, "friction", 0.0, &Reader::number, path);
      const std::vector<double> x0 =
          r.numbers(r.require(n, "initial_state", path), path + ".initial_state", 4);
      const std::size_t nu = static_cast<std::size_t>(input_size(v.dynamics));
      if (v.role != VehicleRole::Obstacle) {
        v.input_lower = r.numbers(r.require(n, "input_lower", path), path + ".input_lower", nu);
        v.input_upper = r.numbers(r.require(n, "input_upper", path), path + ".input_upper", nu);
        for (std::size_t j = 0; j < nu; ++j)
          if (v.input_lower[j] > v.input_upper[j])
            r.fail(n["input_lower"], path + ".input_lower",
                   "lower bound exceeds upper bound at input " + std::to_string(j));
      }
      v.road_boundary = r.optional<bool>(n, "road_boundary", false, &Reader::boolean, path);
      const int index = static_cast<int>(s.game.vehicles.size());
      s.game.vehicles.push_back(v);
      s.initial_states.emplace_back(x0[0], x0[1], x0[2], x0[3]);
      if (v.role != VehicleRole::Obstacle) s.game.players.push_back(index);
      vehicle_nodes[index] = n;

      if (const YAML::Node params = n["parameters"]; params.IsDefined()) {
        if (!params.IsMap()) r.fail(params, path + ".parameters", "expected a mapping");
        for (const auto& kv : params)
          s.game.parameters.push_back({kv.first.as<std::string>(), index,
                                       r.number(kv.second, path + ".parameters." +
                                                               kv.first.as<std::string>())});
      }
    }
  }

  // Costs, behaviours and learned parameters refer to vehicles by name: read them
  // once every vehicle is known.
  void vehicle_references() {
    for (const auto& [index, n] : vehicle_nodes) {
      const std::string path = "vehicles[" + std::to_string(index) + "]";
      if (const YAML::Node costs = n["costs"]; costs.IsDefined()) {
        if (!costs.IsSequence()) r.fail(costs, path + ".costs", "expected a list");
        if (s.game.vehicles[index].role == VehicleRole::Obstacle)
          r.fail(costs, path + ".costs", "obstacles have no costs");
        for (std::size_t j = 0; j < costs.size(); ++j)
          s.game.private_terms.emplace_back(
              index, cost_term(costs[j], index, path + ".costs[" + std::to_string(j) + "]"));
      }
      if (const YAML::Node behaviours = n["behaviours"]; behaviours.IsDefined()) {
        if (!behaviours.IsMap()) r.fail(behaviours, path + ".behaviours", "expected a mapping");
        for (const auto& kv : behaviours) {
          Behaviour b{kv.first.as<std::string>(), index, {}};
          const std::string bpath = path + ".behaviours." + b.name;
          if (!kv.second.IsMap()) r.fail(kv.second, bpath, "expected a mapping");
          for (const auto& pv : kv.second) {
            const std::string pname = pv.first.as<std::string>();
            const int idx = s.game.parameter_index(index, pname);
            if (idx < 0) r.fail(pv.second, bpath + "." + pname, "not a parameter of this vehicle");
            b.values.emplace_back(idx, r.number(pv.second, bpath + "." + pname));
          }
          s.behaviours.push_back(std::move(b));
        }
      }
      if (const YAML::Node learned = n["learned"]; learned.IsDefined()) {
        if (!learned.IsSequence()) r.fail(learned, path + ".learned", "expected a list");
        for (std::size_t j = 0; j < learned.size(); ++j) {
          const std::string pname = r.text(learned[j], path + ".learned");
          const int idx = s.game.parameter_index(index, pname);
          if (idx < 0) r.fail(learned[j], path + ".learned", "'" + pname + "' is not a parameter");
          s.learned_parameters.push_back(idx);
        }
      }
    }
  }

  void collision(const YAML::Node& c) {
    s.game.collision.epsilon = r.number_in(r.require(c, "epsilon", "collision"), "collision.epsilon", 0, 1);
    s.game.collision.nose_scale =
        r.number_in(r.require(c, "nose_scale", "collision"), "collision.nose_scale", 0, 1e6);
    const YAML::Node pairs = r.require(c, "pairs", "collision");
    if (!pairs.IsSequence()) r.fail(pairs, "collision.pairs", "expected a list of pairs");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string path = "collision.pairs[" + std::to_string(i) + "]";
      if (!pairs[i].IsSequence() || pairs[i].size() != 2) r.fail(pairs[i], path, "expected two names");
      const int a = vehicle_named(pairs[i][0], path), b = vehicle_named(pairs[i][1], path);
      if (a == b) r.fail(pairs[i], path, "a vehicle cannot collide with itself");
      s.game.collision_pairs.push_back({a, b});
    }
  }

  solver::PenaltyRule penalty_rule(const YAML::Node& n, const std::string& path) const {
    solver::PenaltyRule p;
    p.initial_penalty = r.optional<double>(n, "initial", p.initial_penalty, &Reader::number, path);
    p.update_factor = r.optional<double>(n, "update_factor", p.update_factor, &Reader::number, path);
    p.increase_threshold =
        r.optional<double>(n, "increase_threshold", p.increase_threshold, &Reader::number, path);
    p.max_penalty = r.optional<double>(n, "max", p.max_penalty, &Reader::number, path);
    if (const std::string err = p.check(path); !err.empty()) r.fail(n, path, err);
    return p;
  }

  void solver_options(const YAML::Node& n, solver::AlmSolver::Options& o,
                      const std::string& where) const {
    const std::string inner_where = where + ".inner";
    o.tolerance = r.optional<double>(n, "tolerance", o.tolerance, &Reader::number, where);
    o.constraint_tolerance = r.optional<double>(n, "constraint_tolerance", o.constraint_tolerance,
                                                &Reader::number, where);
    o.initial_tolerance =
        r.optional<double>(n, "initial_tolerance", o.initial_tolerance, &Reader::number, where);
    o.tolerance_update_factor = r.optional<double>(n, "tolerance_update_factor",
                                                   o.tolerance_update_factor, &Reader::number, where);
    o.max_iterations = static_cast<int>(
        r.optional<double>(n, "max_iterations", o.max_iterations, &Reader::number, where));
    o.max_time = solver::Seconds(
        r.optional<double>(n, "max_time", o.max_time.count(), &Reader::number, where));
    if (n["max_evaluations"].IsDefined())
      o.max_evaluations = r.integer_in(n["max_evaluations"], where + ".max_evaluations", 1,
                                       std::numeric_limits<int>::max());
    if (n["alm_penalty"].IsDefined()) o.alm_penalty = penalty_rule(n["alm_penalty"], where + ".alm_penalty");
    if (n["quadratic_penalty"].IsDefined())
      o.quadratic_penalty = penalty_rule(n["quadratic_penalty"], where + ".quadratic_penalty");
    if (const YAML::Node in = n["inner"]; in.IsDefined()) {
      auto& i = o.inner;
      i.max_iterations = static_cast<int>(
          r.optional<double>(in, "max_iterations", i.max_iterations, &Reader::number, inner_where));
      i.max_time = solver::Seconds(
          r.optional<double>(in, "max_time", i.max_time.count(), &Reader::number, inner_where));
      if (in["max_evaluations"].IsDefined())
        i.max_evaluations = r.integer_in(in["max_evaluations"], inner_where + ".max_evaluations",
                                         1, std::numeric_limits<int>::max());
      i.lbfgs.memory = static_cast<int>(
          r.optional<double>(in, "lbfgs_memory", i.lbfgs.memory, &Reader::number, inner_where));
      i.rescale_lbfgs_on_step_change = r.optional<bool>(
          in, "lbfgs_rescale_on_step_change", i.rescale_lbfgs_on_step_change, &Reader::boolean,
          inner_where);
      if (in["direction"].IsDefined()) {
        const std::string d = r.text(in["direction"], inner_where + ".direction");
        if (d == "lbfgs") i.direction = solver::Direction::Lbfgs;
        else if (d == "structured_lbfgs") i.direction = solver::Direction::StructuredLbfgs;
        else if (d == "gauss_newton_cg") i.direction = solver::Direction::GaussNewtonCg;
        else
          r.fail(in["direction"], inner_where + ".direction",
                 "expected lbfgs, structured_lbfgs or gauss_newton_cg");
      }
      if (in["stop_criterion"].IsDefined()) {
        const std::string c = r.text(in["stop_criterion"], inner_where + ".stop_criterion");
        if (c == "approx_kkt") i.stop_criterion = solver::StopCriterion::ApproxKKT;
        else if (c == "fixed_point_residual") i.stop_criterion = solver::StopCriterion::FixedPointResidual;
        else if (c == "projected_gradient") i.stop_criterion = solver::StopCriterion::ProjectedGradient;
        else
          r.fail(in["stop_criterion"], inner_where + ".stop_criterion",
                 "expected approx_kkt, fixed_point_residual or projected_gradient");
      }
    }
    if (const std::string err = o.check(); !err.empty()) r.fail(n, where, err);
  }

  void learning(const YAML::Node& n) {
    LearningSettings& l = s.learning;
    l.enabled = true;
    l.observations = r.integer_in(r.require(n, "observations", "learning"), "learning.observations", 1, 100);
    l.regularization =
        r.number_in(r.require(n, "regularization", "learning"), "learning.regularization", 0, 1e9);
    l.constraint_scale = r.number_in(r.require(n, "constraint_scale", "learning"),
                                     "learning.constraint_scale", 1e-9, 1e9);
    const std::string w = r.text(r.require(n, "multiplier_warm_start", "learning"),
                                 "learning.multiplier_warm_start");
    if (w == "negated") l.negate_multipliers = true;
    else if (w == "as_is") l.negate_multipliers = false;
    else r.fail(n["multiplier_warm_start"], "learning.multiplier_warm_start", "expected negated or as_is");
    l.fit_bound_multipliers =
        r.optional<bool>(n, "fit_bound_multipliers", false, &Reader::boolean, "learning");
    solver_options(r.require(n, "solver", "learning"), l.solver, "learning.solver");
  }
};

}  // namespace

const Behaviour& Scenario::behaviour(int vehicle, const std::string& behaviour_name) const {
  for (const Behaviour& b : behaviours)
    if (b.vehicle == vehicle && b.name == behaviour_name) return b;
  throw ScenarioError("scenario '" + this->name + "': vehicle '" + game.vehicles[vehicle].name +
                      "' has no behaviour '" + behaviour_name + "'");
}

std::vector<double> Scenario::with_behaviour(std::vector<double> theta, const Behaviour& b) const {
  for (const auto& [idx, value] : b.values) theta[static_cast<std::size_t>(idx)] = value;
  return theta;
}

Scenario parse_scenario(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  Parser p{Reader(origin), {}, {}};
  if (!root.IsMap()) p.r.fail(root, "(top level)", "expected a mapping");
  p.s.name = p.r.text(p.r.require(root, "scenario", "(top level)"), "scenario");
  p.s.game.ts = p.r.number_in(p.r.require(root, "sampling_time", "(top level)"), "sampling_time", 1e-4, 10);
  p.s.game.horizon = p.r.integer_in(p.r.require(root, "horizon", "(top level)"), "horizon", 1, 1000);
  p.s.steps = p.r.integer_in(p.r.require(root, "steps", "(top level)"), "steps", 1, 1000000);
  const YAML::Node road = p.r.require(root, "road", "(top level)");
  p.s.game.road.lower_edge = p.r.number(p.r.require(road, "lower_edge", "road"), "road.lower_edge");
  p.s.game.road.upper_edge = p.r.number(p.r.require(road, "upper_edge", "road"), "road.upper_edge");
  if (p.s.game.road.lower_edge >= p.s.game.road.upper_edge)
    p.r.fail(road, "road", "lower_edge must be below upper_edge");
  const YAML::Node lanes = p.r.require(road, "lane_centres", "road");
  p.s.game.road.lane_centres = p.r.numbers(lanes, "road.lane_centres", lanes.size());
  p.vehicles(p.r.require(root, "vehicles", "(top level)"));
  if (p.s.game.players.empty()) p.r.fail(root["vehicles"], "vehicles", "no autonomous or human player");
  p.vehicle_references();
  if (const YAML::Node shared = root["shared_costs"]; shared.IsDefined()) {
    if (!shared.IsSequence()) p.r.fail(shared, "shared_costs", "expected a list");
    for (std::size_t j = 0; j < shared.size(); ++j) {
      const std::string path = "shared_costs[" + std::to_string(j) + "]";
      // Shared terms couple players: only proximity between two named vehicles, with
      // a constant weight (a parameter would belong to one player only).
      if (p.r.text(p.r.require(shared[j], "type", path), path + ".type") != "proximity" ||
          !shared[j]["between"].IsDefined())
        p.r.fail(shared[j], path, "shared costs must be of type proximity with 'between'");
      if (const YAML::Node w = shared[j]["weight"]; w.IsDefined()) p.r.number(w, path + ".weight");
      p.s.game.shared_terms.push_back(p.cost_term(shared[j], p.s.game.players.front(), path));
    }
  }
  p.collision(p.r.require(root, "collision", "(top level)"));
  if (const YAML::Node solver = root["solver"]; solver.IsDefined())
    p.solver_options(solver, p.s.solver, "solver");
  if (const YAML::Node learning = root["learning"]; learning.IsDefined()) p.learning(learning);
  return p.s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path);
}

}  // namespace gpgstack::game
