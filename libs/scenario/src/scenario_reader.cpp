// Scenario files, read strictly (gpgstack_config): every key is known, every number
// is in a range that makes physical sense (scenario_limits.hpp), and references
// between vehicles are checked for meaning, not only for existence.
#include "gpgstack/config/node.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/scenario/scenario_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace gpgstack::scenario {

namespace {

using config::Map;
using config::Node;
using game::VehicleRole;

// The range of input i of a model: acceleration, then steering for the bicycle.
double input_magnitude_limit(game::DynamicsModel model, int i) {
  return (model == game::DynamicsModel::KinematicBicycle && i == 1) ? limits::kMaxSteering
                                                                    : limits::kMaxAcceleration;
}

double weight_value(const Node& n) { return n.number_in(0.0, limits::kMaxWeight); }

// The work limit of the deterministic mode (solver[.inner].max_evaluations):
// unlimited when absent.
constexpr int kMaxEvaluations = std::numeric_limits<int>::max();

class ScenarioReader {
 public:
  Scenario read(const Node& root_node) {
    Map root = root_node.map();
    s_.name = root.required("scenario").text();
    s_.game.ts = root.required("sampling_time")
                     .number_in(limits::kMinSamplingTime, limits::kMaxSamplingTime);
    s_.game.horizon = root.required("horizon").int_in(1, limits::kMaxHorizon);
    s_.steps = root.required("steps").int_in(1, limits::kMaxSteps);
    s_.game.fallback_stages = std::min(s_.game.fallback_stages, s_.game.horizon);
    if (const auto k = root.optional("fallback_stages"))
      s_.game.fallback_stages = k->int_in(1, s_.game.horizon);
    road(root.required("road"));
    vehicles(root.required("vehicles"));
    vehicle_references();
    if (const auto shared = root.optional("shared_costs")) shared_costs(*shared);
    collision(root.required("collision"));
    if (const auto solver = root.optional("solver")) solver_options(*solver, s_.solver);
    // The exact model holds its margin at the samples with what the solver may
    // leave of every constraint on either side of the line added.
    s_.game.collision.tolerance_allowance = 2 * s_.solver.constraint_tolerance;
    if (const auto learning = root.optional("learning")) this->learning(*learning);
    if (!learned_.empty() && !s_.learning)
      learned_.front().fail("learned parameters need a top-level 'learning' section");
    root.finish();
    return std::move(s_);
  }

 private:
  struct VehicleEntry {
    int index;
    Node node;
    Map map;
  };

  void road(const Node& n) {
    Map m = n.map();
    game::Road& road = s_.game.road;
    road.lower_edge =
        m.required("lower_edge").number_in(-limits::kMaxCoordinate, limits::kMaxCoordinate);
    const Node upper = m.required("upper_edge");
    road.upper_edge = upper.number_in(-limits::kMaxCoordinate, limits::kMaxCoordinate);
    if (road.lower_edge >= road.upper_edge) upper.fail("must be above road.lower_edge");
    for (const Node& lane : m.required("lane_centres").items(1, 64))
      road.lane_centres.push_back(lane.number_in(road.lower_edge, road.upper_edge));
    m.finish();
  }

  int vehicle_named(const Node& n) const {
    const std::string name = n.text();
    const int v = s_.game.vehicle_index(name);
    if (v < 0) n.fail("unknown vehicle '" + name + "'");
    return v;
  }

  bool is_player(int v) const { return s_.game.vehicles[v].role != VehicleRole::Obstacle; }

  void shape(const Node& n, game::Vehicle& v) {
    Map m = n.map();
    v.shape.lr = m.required("lr").number_in(limits::kMinDimension, limits::kMaxDimension);
    v.shape.lf = m.required("lf").number_in(limits::kMinDimension, limits::kMaxDimension);
    v.shape.width = m.required("width").number_in(limits::kMinDimension, limits::kMaxDimension);
    m.finish();
  }

  Eigen::Vector4d initial_state(const Node& n) const {
    const std::vector<Node> x = n.items(4, 4);
    const double c = limits::kMaxCoordinate;
    return {x[0].number_in(-c, c), x[1].number_in(-c, c), x[2].number_in(-2 * M_PI, 2 * M_PI),
            x[3].number_in(-limits::kMaxReverseSpeed, limits::kMaxSpeed)};
  }

  void input_bounds(Map& m, game::Vehicle& v) const {
    const std::size_t nu = static_cast<std::size_t>(game::input_size(v.dynamics));
    const std::vector<Node> lower = m.required("input_lower").items(nu, nu);
    const std::vector<Node> upper = m.required("input_upper").items(nu, nu);
    for (std::size_t j = 0; j < nu; ++j) {
      const double limit = input_magnitude_limit(v.dynamics, static_cast<int>(j));
      v.input_lower.push_back(lower[j].number_in(-limit, limit));
      v.input_upper.push_back(upper[j].number_in(-limit, limit));
      if (v.input_lower[j] > v.input_upper[j]) lower[j].fail("exceeds its upper bound");
    }
  }

  void vehicles(const Node& list) {
    for (const Node& n : list.items(1, limits::kMaxVehicles)) {
      Map m = n.map();
      game::Vehicle v;
      const Node name = m.required("name");
      v.name = name.text();
      if (v.name.empty()) name.fail("must not be empty");
      if (s_.game.vehicle_index(v.name) >= 0) name.fail("'" + v.name + "' is used twice");
      v.role = m.required("role").choice(game::kVehicleRoleNames);
      v.dynamics = m.required("dynamics").choice(game::kDynamicsModelNames);
      shape(m.required("shape"), v);
      v.dynamics_parameters.lr = v.shape.lr;
      v.dynamics_parameters.lf = v.shape.lf;
      if (const auto f = m.optional("friction"))
        v.dynamics_parameters.friction = f->number_in(0.0, limits::kMaxFriction);
      const Eigen::Vector4d x0 = initial_state(m.required("initial_state"));
      if (v.role != VehicleRole::Obstacle) {
        if (game::input_size(v.dynamics) == 0)
          m.required("dynamics").fail("a player needs a model with inputs");
        input_bounds(m, v);
      }
      if (const auto r = m.optional("road_boundary")) v.road_boundary = r->boolean();
      const int index = static_cast<int>(s_.game.vehicles.size());
      if (const auto params = m.optional("parameters")) {
        Map pm = params->map();
        const auto entries = pm.entries();
        if (entries.size() > static_cast<std::size_t>(limits::kMaxParametersPerVehicle))
          params->fail(std::to_string(entries.size()) + " parameters, more than the limit of " +
                       std::to_string(limits::kMaxParametersPerVehicle));
        for (const auto& [pname, value] : entries)
          s_.game.parameters.push_back({pname, index, weight_value(value)});
      }
      s_.game.vehicles.push_back(v);
      s_.initial_states.push_back(x0);
      if (v.role != VehicleRole::Obstacle) s_.game.players.push_back(index);
      entries_.push_back({index, n, std::move(m)});
    }
    if (s_.game.players.empty()) list.fail("no autonomous or human player");
  }

  // A weight is the name of one of the owner's parameters, or a constant.
  game::Weight weight(Map& term, int owner) const {
    const auto w = term.optional("weight");
    if (!w) return {};
    if (w->is_scalar() && !w->is_quoted()) {
      if (const int idx = s_.game.parameter_index(owner, w->text()); idx >= 0) return {idx, 1.0};
      if (w->is_number()) return {-1, weight_value(*w)};
    }
    w->fail("expected a number or the name of a parameter of '" + s_.game.vehicles[owner].name +
            "'");
  }

  game::ProximityCost proximity(Map& m, int owner, bool shared) const {
    game::ProximityCost c;
    if (shared) {
      const std::vector<Node> b = m.required("between").items(2, 2);
      c.a = vehicle_named(b[0]);
      c.b = vehicle_named(b[1]);
      if (c.a == c.b) b[1].fail("a proximity cost needs two different vehicles");
      if (!is_player(c.a) || !is_player(c.b))
        m.node().fail("a shared cost couples two players: '" +
                      s_.game.vehicles[is_player(c.a) ? c.b : c.a].name + "' is an obstacle");
    } else {
      c.a = owner;
      const Node other = m.required("other");
      c.b = vehicle_named(other);
      if (c.b == owner) other.fail("a proximity cost needs two different vehicles");
    }
    c.kappa = m.required("kappa").number_in(0.0, limits::kMaxWeight);
    c.sigma_x = m.required("sigma_x").number_in(1e-3, limits::kMaxCoordinate);
    c.sigma_y = m.required("sigma_y").number_in(1e-3, limits::kMaxCoordinate);
    return c;
  }

  game::CostTerm cost_term(const Node& n, int owner, bool shared) const {
    Map m = n.map();
    const Node type_node = m.required("type");
    const std::string type = type_node.text();
    const game::Weight w = weight(m, shared ? s_.game.players.front() : owner);
    game::CostTerm term;
    if (shared && type != "proximity") type_node.fail("shared costs must be of type proximity");
    if (type == "lane") {
      term = game::LaneCost{
          owner, m.required("lane_y").number_in(s_.game.road.lower_edge, s_.game.road.upper_edge),
          w};
    } else if (type == "input") {
      const int nu = game::input_size(s_.game.vehicles[owner].dynamics);
      term = game::InputCost{owner, m.required("input").int_in(0, nu - 1), w};
    } else if (type == "headway") {
      const Node leader = m.required("leader");
      const int l = vehicle_named(leader);
      if (l == owner) leader.fail("a vehicle cannot keep a headway to itself");
      term = game::HeadwayCost{owner, l, m.required("desired_gap").number_in(0.0, 1000.0), w};
    } else if (type == "speed") {
      term = game::SpeedCost{
          owner, m.required("speed").number_in(-limits::kMaxReverseSpeed, limits::kMaxSpeed), w};
    } else if (type == "proximity") {
      game::ProximityCost c = proximity(m, owner, shared);
      if (shared && w.parameter >= 0)
        m.required("weight").fail(
            "a shared term's weight is a number (a parameter belongs to one player)");
      c.weight = w;
      term = c;
    } else {
      type_node.fail("unknown cost type '" + type +
                     "': expected lane, input, headway, speed or proximity");
    }
    m.finish();
    return term;
  }

  // Costs, behaviours and learned parameters refer to vehicles and parameters by
  // name: read them once every vehicle is known.
  void vehicle_references() {
    for (VehicleEntry& e : entries_) {
      Map& m = e.map;
      const bool obstacle = !is_player(e.index);
      if (const auto costs = m.optional("costs")) {
        if (obstacle) costs->fail("obstacles have no costs");
        for (const Node& c : costs->items())
          s_.game.private_terms.emplace_back(e.index, cost_term(c, e.index, false));
      }
      if (const auto behaviours = m.optional("behaviours")) {
        if (obstacle) behaviours->fail("obstacles have no behaviours");
        Map bm = behaviours->map();
        for (const auto& [bname, values] : bm.entries()) {
          Behaviour b{bname, e.index, {}};
          Map vm = values.map();
          for (const auto& [pname, value] : vm.entries()) {
            const int idx = s_.game.parameter_index(e.index, pname);
            if (idx < 0) value.fail("not a parameter of '" + s_.game.vehicles[e.index].name + "'");
            b.values.emplace_back(idx, weight_value(value));
          }
          s_.behaviours.push_back(std::move(b));
        }
      }
      if (const auto goal = m.optional("goal")) {
        if (s_.game.vehicles[e.index].role != VehicleRole::Autonomous)
          goal->fail("only autonomous cars have goals");
        s_.goals.push_back(goal_of(*goal, e.index));
      }
      if (const auto learned = m.optional("learned")) {
        // An autonomous car's list: what the other cars learn while its shared
        // parameters are missing or expired (vehicle-to-vehicle sharing).
        const bool autonomous = s_.game.vehicles[e.index].role == VehicleRole::Autonomous;
        if (!autonomous && s_.game.vehicles[e.index].role != VehicleRole::Human)
          learned->fail("only human drivers' and autonomous cars' parameters are learned");
        for (const Node& p : learned->items(1)) {
          const int idx = s_.game.parameter_index(e.index, p.text());
          if (idx < 0)
            p.fail("'" + p.text() + "' is not a parameter of '" + s_.game.vehicles[e.index].name +
                   "'");
          std::vector<int>& list = autonomous ? s_.learned_when_unshared : learned_indices_;
          if (std::find(list.begin(), list.end(), idx) != list.end())
            p.fail("'" + p.text() + "' is listed twice");
          list.push_back(idx);
          learned_.push_back(p);
        }
      }
      m.finish();
    }
  }

  void shared_costs(const Node& list) {
    for (const Node& c : list.items()) s_.game.shared_terms.push_back(cost_term(c, -1, true));
  }

  void collision(const Node& n) {
    Map m = n.map();
    game::CollisionSettings& c = s_.game.collision;
    if (const auto model = m.optional("model")) c.model = model->choice(game::kCollisionModelNames);
    if (c.model == game::CollisionModel::ProductForm) {
      c.epsilon = m.required("epsilon").number_in(0.0, 1.0);
      c.nose_scale = m.required("nose_scale").number_in(0.0, 1e6);
    } else {
      // margin: the distance kept between every pair, checked by the plan check.
      c.margin = m.required("margin").number_in(0.0, limits::kMaxCollisionMargin);
      if (const auto guide = m.optional("guide")) side_guide(*guide, c.guide);
      for (const char* key : {"epsilon", "nose_scale"})
        if (const auto unused = m.optional(key)) {
          std::string why = "belongs to the product_form model, not to ";
          why += game::kCollisionModelNames.name(c.model);
          unused->fail(why);
        }
    }
    for (const Node& pair : m.required("pairs").items()) {
      const std::vector<Node> ab = pair.items(2, 2);
      const int a = vehicle_named(ab[0]), b = vehicle_named(ab[1]);
      if (a == b) pair.fail("a vehicle cannot collide with itself");
      if (!is_player(a) && !is_player(b)) pair.fail("two obstacles: nobody can act on this pair");
      for (const auto& [pa, pb] : s_.game.collision_pairs)
        if ((pa == a && pb == b) || (pa == b && pb == a)) pair.fail("the pair is listed twice");
      s_.game.collision_pairs.push_back({a, b});
    }
    m.finish();
  }

  Goal goal_of(const Node& n, int vehicle) {
    Map m = n.map();
    Goal g;
    g.vehicle = vehicle;
    g.type = m.required("type").choice(kGoalTypeNames);
    switch (g.type) {
      case Goal::Type::Lane:
        g.lane_y = m.required("lane_y").number_in(s_.game.road.lower_edge, s_.game.road.upper_edge);
        break;
      case Goal::Type::Pass: {
        const Node other = m.required("vehicle");
        g.other = vehicle_named(other);
        if (g.other == vehicle) other.fail("a car cannot pass itself");
        break;
      }
      case Goal::Type::Reach: g.x = m.required("x").number_in(-1e6, 1e6); break;
    }
    if (const auto v = m.optional("lateral_tolerance"))
      g.lateral_tolerance = v->number_in(0.01, 10.0);
    if (const auto v = m.optional("heading_tolerance"))
      g.heading_tolerance = v->number_in(1e-3, 1.5);
    m.finish();
    return g;
  }

  // collision.guide (separating_hyperplane only): game::SideGuideSettings.
  void side_guide(const Node& n, game::SideGuideSettings& g) const {
    Map m = n.map();
    if (const auto v = m.optional("enabled")) g.enabled = v->boolean();
    if (const auto v = m.optional("horizon")) {
      g.horizon = v->int_in(0, limits::kMaxHorizon);
      if (g.horizon != 0 && g.horizon < s_.game.horizon) {
        std::string why =
            "the guide's horizon must be 0 (twice the game's) or at least the game's ";
        why += std::to_string(s_.game.horizon);
        v->fail(why);
      }
    }
    if (const auto v = m.optional("lock_half_width")) g.lock_half_width = v->number_in(1e-3, M_PI);
    if (const auto v = m.optional("budget_share")) g.budget_share = v->number_in(0.01, 0.9);
    m.finish();
  }

  solver::PenaltyRule penalty_rule(const Node& n, solver::PenaltyRule p) const {
    Map m = n.map();
    if (const auto v = m.optional("initial")) p.initial_penalty = v->number_in(1e-12, 1e12);
    if (const auto v = m.optional("update_factor")) p.update_factor = v->number_in(1.0, 1e6);
    if (const auto v = m.optional("increase_threshold"))
      p.increase_threshold = v->number_in(0.0, 1.0);
    if (const auto v = m.optional("max")) p.max_penalty = v->number_in(1e-12, 1e20);
    m.finish();
    if (const std::string err = p.check(n.key()); !err.empty()) n.fail(err);
    return p;
  }

  void inner_options(const Node& n, solver::PanocSolver::Options& i) const {
    Map m = n.map();
    if (const auto v = m.optional("max_iterations")) i.max_iterations = v->int_in(0, 100000000);
    if (const auto v = m.optional("max_time"))
      i.max_time = solver::Seconds(v->number_in(0.0, 3600.0));
    if (const auto v = m.optional("max_evaluations"))
      i.max_evaluations = v->int_in(1, kMaxEvaluations);
    if (const auto v = m.optional("lbfgs_memory")) i.lbfgs.memory = v->int_in(1, 1000);
    if (const auto v = m.optional("lbfgs_rescale_on_step_change"))
      i.rescale_lbfgs_on_step_change = v->boolean();
    if (const auto v = m.optional("direction")) i.direction = v->choice(solver::kDirectionNames);
    if (const auto v = m.optional("stop_criterion"))
      i.stop_criterion = v->choice(solver::kStopCriterionNames);
    if (const auto v = m.optional("cg_max_iterations")) i.cg_max_iterations = v->int_in(1, 10000);
    if (const auto v = m.optional("cg_tolerance")) i.cg_tolerance = v->number_in(1e-12, 0.999999);
    if (const auto v = m.optional("cg_damping")) i.cg_damping = v->number_in(0.0, 1e6);
    if (const auto v = m.optional("cg_damping_increase"))
      i.cg_damping_increase = v->number_in(1.0, 1e6);
    if (const auto v = m.optional("cg_max_damping")) i.cg_max_damping = v->number_in(0.0, 1e12);
    m.finish();
  }

  void solver_options(const Node& n, solver::AlmSolver::Options& o) const {
    Map m = n.map();
    if (const auto v = m.optional("tolerance")) o.tolerance = v->number_in(1e-14, 1e6);
    if (const auto v = m.optional("constraint_tolerance"))
      o.constraint_tolerance = v->number_in(1e-14, 1e6);
    if (const auto v = m.optional("initial_tolerance"))
      o.initial_tolerance = v->number_in(1e-14, 1e6);
    if (const auto v = m.optional("tolerance_update_factor"))
      o.tolerance_update_factor = v->number_in(1e-6, 1.0);
    if (const auto v = m.optional("max_iterations")) o.max_iterations = v->int_in(0, 1000000);
    if (const auto v = m.optional("max_time"))
      o.max_time = solver::Seconds(v->number_in(0.0, 3600.0));
    if (const auto v = m.optional("max_evaluations"))
      o.max_evaluations = v->int_in(1, kMaxEvaluations);
    if (const auto v = m.optional("stall_iterations"))
      o.stall_iterations = v->int_in(0, solver::AlmSolver::Options::kMaxStallIterations);
    if (const auto v = m.optional("stall_decrease"))
      o.stall_decrease = v->number_in(1e-6, 0.999999);
    if (const auto v = m.optional("stall_min_violation"))
      o.stall_min_violation = v->number_in(0.0, 1e12);
    if (const auto v = m.optional("alm_penalty")) o.alm_penalty = penalty_rule(*v, o.alm_penalty);
    if (const auto v = m.optional("quadratic_penalty"))
      o.quadratic_penalty = penalty_rule(*v, o.quadratic_penalty);
    if (const auto v = m.optional("inner")) inner_options(*v, o.inner);
    m.finish();
    if (const std::string err = o.check(); !err.empty()) n.fail(err);
  }

  void learning(const Node& n) {
    Map m = n.map();
    learning::OnlineLearnerOptions l;
    l.problem.observations = m.required("observations").int_in(1, 100);
    l.problem.regularization = m.required("regularization").number_in(0.0, 1e9);
    l.problem.constraint_scale = m.required("constraint_scale").number_in(1e-9, 1e9);
    l.negate_multipliers = m.required("multiplier_warm_start").choice(kMultiplierWarmStartNames);
    if (const auto v = m.optional("fit_bound_multipliers")) l.fit_bound_multipliers = v->boolean();
    if (const auto v = m.optional("apply_unconverged")) l.apply_unconverged = v->boolean();
    if (const auto v = m.optional("inactive_threshold"))
      l.inactive_threshold = v->number_in(0.0, 1e6);
    solver_options(m.required("solver"), l.solver);
    m.finish();
    if (learned_indices_.empty()) n.fail("no vehicle lists 'learned' parameters");
    l.problem.learned = learned_indices_;
    if (const std::string err = l.problem.check(s_.game.parameters.size()); !err.empty())
      n.fail(err);
    s_.learning = std::move(l);
  }

  // learning.multiplier_warm_start: μ = max(0, −y) ("negated", the KKT sign) or
  // max(0, y) ("as_is", the authors' code).
  static constexpr names::NameTable kMultiplierWarmStartNames{
      std::pair{true, std::string_view("negated")}, std::pair{false, std::string_view("as_is")}};

  Scenario s_;
  std::vector<VehicleEntry> entries_;
  std::vector<int> learned_indices_;
  std::vector<Node> learned_;  // where each learned parameter was named
};

}  // namespace

Scenario parse_scenario(const std::string& yaml, const std::string& origin) {
  return ScenarioReader().read(config::Document::parse(yaml, origin).root());
}

Scenario load_scenario(const std::string& path) {
  return ScenarioReader().read(config::Document::load(path).root());
}

}  // namespace gpgstack::scenario
