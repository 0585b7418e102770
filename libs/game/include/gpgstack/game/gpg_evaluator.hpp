#pragma once
// The numerical core of the GPG in single shooting, for any scalar type T:
// forward simulation, stage costs, constraints, and the adjoint sweep
//   grad = w·∇P + J_gᵀy + J_hᵀv.
// The sweep goes back through each RK4 step by reverse mode over its stages (the
// forward pass keeps the stage points), takes the cost terms' gradients in closed
// form, the active collision constraints' in closed form too, and the road
// constraints' from a three-direction Jet.
// T = double gives values and exact gradients (GpgProblem); T a Jet seeded along a
// direction d gives, from the same code, exact directional derivatives of those
// gradients, i.e. Hessian-vector products (the learner). Storage is allocated at
// construction; simulate/adjoint do not allocate.
#include "gpgstack/game/between_samples.hpp"
#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/cost_terms.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/game/game_layout.hpp"
#include "gpgstack/game/jet.hpp"
#include "gpgstack/game/obca.hpp"
#include "gpgstack/game/reach_bounds.hpp"
#include "gpgstack/game/road.hpp"
#include "gpgstack/game/separating_hyperplane.hpp"
#include "gpgstack/game/separation.hpp"
#include "gpgstack/game/stage_cost.hpp"

#include <memory>
#include <type_traits>
#include <vector>

namespace gpgstack::game {

template <class T>
class GpgEvaluator {
 public:
  using Index = solver::Index;

  GpgEvaluator(std::shared_ptr<const GameDefinition> def, std::shared_ptr<const GameLayout> layout)
      : def_(std::move(def)), layout_(std::move(layout)) {
    const std::size_t nv = def_->vehicles.size();
    states_.assign(nv, std::vector<State<T>>(layout_->horizon + 1, State<T>::Constant(T(0.0))));
    held_.assign(nv, {T(0.0), T(0.0)});
    adjoint_.assign(nv, State<T>::Constant(T(0.0)));
    stages_.assign(nv, std::vector<Rk4Stages<T>>(layout_->horizon));
    headings_.assign(nv, std::vector<std::array<double, 2>>(layout_->horizon + 1, {1.0, 0.0}));
    if constexpr (!std::is_same_v<T, double>)
      heading_jets_.assign(nv,
                           std::vector<std::array<T, 2>>(layout_->horizon + 1, {T(1.0), T(0.0)}));
    const std::size_t pairs = static_cast<std::size_t>(layout_->pairs);
    margins_.assign(pairs, {0.0, 0.0});
    start_margins_.assign(pairs, {0.0, 0.0});
    references_.assign(pairs * static_cast<std::size_t>(layout_->horizon), {0.0, 0.0});
    if (layout_->separator_variables > 0 &&
        def_->collision.model == CollisionModel::SeparatingHyperplane)
      normals_.assign(pairs * static_cast<std::size_t>(layout_->horizon), {T(1.0), T(0.0)});
    interacts_.assign(pairs, 1);
    reach_.assign(nv, ReachBox{});
  }

  const GameDefinition& definition() const { return *def_; }
  const GameLayout& layout() const { return *layout_; }

  /// x_0 of every vehicle and the inputs obstacles hold; rolls the obstacles out.
  void set_initial_states(const std::vector<Eigen::Vector4d>& x0,
                          const std::vector<Eigen::Vector2d>& held) {
    for (std::size_t v = 0; v < x0.size(); ++v) {
      for (int i = 0; i < kStateSize; ++i) states_[v][0][i] = T(x0[v][i]);
      held_[v] = {T(held[v][0]), T(held[v][1])};
      if (layout_->is_player(static_cast<int>(v))) continue;
      const Vehicle& veh = def_->vehicles[v];
      for (int k = 0; k < layout_->horizon; ++k)
        states_[v][k + 1] = rk4_step<T>(veh.dynamics, veh.dynamics_parameters, def_->ts,
                                        states_[v][k], held_[v].data());
      update_headings(static_cast<int>(v));
    }
    if (def_->collision.model == CollisionModel::SeparatingHyperplane) update_separator_data(x0);
  }

  /// Separator model, for the present initial states: the margins (D_A, D_B) of
  /// pair q, the distance each side keeps from the line at the samples (half the
  /// margin and the solver's allowance, plus what the side's corners can swing out
  /// between samples).
  const std::array<double, 2>& separator_margins(int q) const {
    return margins_[static_cast<std::size_t>(q)];
  }
  /// The same for the start of the first step, at the measured states: no more
  /// than what they have (half their distance each), since nothing can change it.
  const std::array<double, 2>& first_separator_margins(int q) const {
    return start_margins_[static_cast<std::size_t>(q)];
  }
  /// Separator model: whether pair q can come within its margins over the
  /// horizon from the present initial states (reach_bounds.hpp); a pair that
  /// cannot carries no constraint in this solve (its h is 0).
  bool pair_interacts(int q) const { return interacts_[static_cast<std::size_t>(q)] != 0; }
  /// The reference point m of pair q's separator of step k: the pair's midpoint
  /// in the middle of the step, extrapolated at constant velocity from the
  /// measured states.
  const double* separator_reference(int k, int q) const {
    return references_[static_cast<std::size_t>(k) * static_cast<std::size_t>(layout_->pairs) +
                       static_cast<std::size_t>(q)]
        .data();
  }

  /// Rolls the players out under u.
  void simulate(const T* u) {
    for (int v : def_->players) {
      const Vehicle& veh = def_->vehicles[v];
      for (int k = 0; k < layout_->horizon; ++k)
        states_[v][k + 1] = rk4_step<T>(veh.dynamics, veh.dynamics_parameters, def_->ts,
                                        states_[v][k], input(u, v, k), &stages_[v][k]);
      update_headings(v);
    }
    // The separators' normals, once per pair and step: each serves the constraints
    // at both ends of its step and their gradients (four uses).
    for (std::size_t i = 0; i < normals_.size(); ++i)
      normals_[i] = separator_normal<T>(u + layout_->separator_offset +
                                        static_cast<Index>(i) * layout_->separator_variables);
  }

  const State<T>& state(int vehicle, int k) const { return states_[vehicle][k]; }
  const std::vector<State<T>>& trajectory(int vehicle) const { return states_[vehicle]; }

  const T* input(const T* u, int vehicle, int k) const {
    return layout_->is_player(vehicle) ? u + layout_->input_index(vehicle, k)
                                       : held_[vehicle].data();
  }

  /// Stage-k cost on x_{k+1}, u_k: all private terms (only_player < 0) or those of
  /// one player, plus the shared terms. After simulate(u).
  T stage_cost(int k, const T* u, const std::vector<double>& theta, int only_player) const {
    return game::stage_cost<T>(
        *def_, theta, [&](int v) { return states_[v][k + 1].data(); },
        [&](int v) { return input(u, v, k); }, only_player);
  }

  /// out[j] = Σ_k Σ_{terms weighted by θ_j} feature: the potential is θᵀout + the
  /// terms with constant weights. After simulate(u).
  void parameter_features(const T* u, T* out) const {
    for (int k = 0; k < layout_->horizon; ++k)
      for (const auto& [owner, term] : def_->private_terms) {
        const Weight& w = weight_of(term);
        if (w.parameter < 0) continue;
        const TermSupport s = support(term);
        const int second = s.second >= 0 ? s.second : s.first;
        out[w.parameter] += feature<T>(term, states_[s.first][k + 1].data(),
                                       states_[second][k + 1].data(), input(u, s.first, k),
                                       def_->vehicles[s.first].shape, def_->vehicles[second].shape);
      }
  }

  /// Road constraints of stage k into g (the full vector). After simulate(u).
  void road_constraints(int k, T* g) const {
    for (std::size_t r = 0; r < layout_->road_vehicles.size(); ++r) {
      const int v = layout_->road_vehicles[r];
      const auto c = road_constraints_of(v, k + 1);
      const Index base = layout_->road_index(k, static_cast<int>(r));
      for (int j = 0; j < kRoadConstraintsPerVehicle; ++j) g[base + j] = c[j];
    }
  }

  /// Collision constraints of stage k into h (the full vector). After simulate(u).
  void collision_constraints(int k, const T* u, T* h) const {
    if (def_->collision.model == CollisionModel::SeparatingHyperplane) {
      separator_constraints_of_stage(k, u, h);
      return;
    }
    if (def_->collision.model == CollisionModel::DualObca) {
      const double d = def_->collision.margin + def_->collision.tolerance_allowance;
      for (int q = 0; q < layout_->pairs; ++q) {
        const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
        T ca, sa, cb, sb;
        heading_trig(a, k + 1, ca, sa);
        heading_trig(b, k + 1, cb, sb);
        const auto c = obca_constraints<T>(
            states_[a][k + 1].data(), ca, sa, def_->vehicles[a].shape, states_[b][k + 1].data(), cb,
            sb, def_->vehicles[b].shape, u + layout_->separator_index(k, q), d);
        const Index base = layout_->collision_index(k, q);
        for (int j = 0; j < kObcaConstraintsPerPair; ++j) h[base + j] = c[j];
      }
      return;
    }
    for (int q = 0; q < layout_->pairs; ++q) {
      const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
      const Index base = layout_->collision_index(k, q);
      if (apart(a, b, k + 1)) {
        for (int j = 0; j < kCollisionConstraintsPerPair; ++j) h[base + j] = T(0.0);
        continue;
      }
      T ca, sa, cb, sb;
      heading_trig(a, k + 1, ca, sa);
      heading_trig(b, k + 1, cb, sb);
      const auto c = pair_collision_constraints<T>(
          states_[a][k + 1].data(), ca, sa, def_->vehicles[a].shape, states_[b][k + 1].data(), cb,
          sb, def_->vehicles[b].shape, def_->collision);
      for (int j = 0; j < kCollisionConstraintsPerPair; ++j) h[base + j] = c[j];
    }
  }

  /// grad = cost_weight·∇P + J_gᵀy + J_hᵀv (y or v null: left out), one backward
  /// sweep over the horizon. After simulate(u) with the same u.
  void adjoint(const T* u, const std::vector<double>& theta, double cost_weight, const T* y,
               const T* v, T* grad) {
    const GameLayout& L = *layout_;
    for (Index i = 0; i < L.dims.n; ++i) grad[i] = T(0.0);
    for (State<T>& l : adjoint_) l.setConstant(T(0.0));
    for (int k = L.horizon - 1; k >= 0; --k) {
      // 1. Stage-k terms, all on x_{k+1}: their gradients seed λ_{k+1}.
      if (cost_weight != 0) {
        for (const auto& [owner, term] : def_->private_terms)
          add_term_gradient(term, k, u, theta, cost_weight, grad);
        for (const CostTerm& term : def_->shared_terms)
          add_term_gradient(term, k, u, theta, cost_weight, grad);
      }
      if (y != nullptr) add_road_gradient(k, y);
      if (v != nullptr) add_collision_gradient(k, u, v, grad);
      // 2. Through x_{k+1} = F(x_k, u_k): ∇_{u_k} += Bᵀλ_{k+1}, λ_k = Aᵀλ_{k+1},
      //    by reverse mode through the RK4 stages.
      for (std::size_t p = 0; p < def_->players.size(); ++p) {
        const int veh = def_->players[p];
        const Vehicle& vd = def_->vehicles[veh];
        T u_bar[kMaxInputSize] = {T(0.0), T(0.0)};
        State<T> x_bar;
        rk4_vjp<T>(vd.dynamics, vd.dynamics_parameters, def_->ts, states_[veh][k], input(u, veh, k),
                   stages_[veh][k], adjoint_[veh], x_bar, u_bar);
        const Index base = L.input_index(veh, k);
        for (int i = 0; i < L.input_sizes[p]; ++i) grad[base + i] += u_bar[i];
        adjoint_[veh] = x_bar;
      }
    }
  }

 private:
  void update_separator_data(const std::vector<Eigen::Vector4d>& x0) {
    const CollisionSettings& c = def_->collision;
    const double duration = def_->ts * layout_->horizon;
    const double half = 0.5 * (c.margin + c.tolerance_allowance);
    const auto swing = [&](int v) {
      const Vehicle& veh = def_->vehicles[static_cast<std::size_t>(v)];
      const double accel = body_point_acceleration_bound(veh, speed_bound(veh, x0[v][3], duration));
      return between_samples_swing(accel, def_->ts);
    };
    for (std::size_t v = 0; v < def_->vehicles.size(); ++v) {
      const Vehicle& veh = def_->vehicles[v];
      ReachBox& box = reach_[v];
      if (layout_->is_player(static_cast<int>(v))) {
        box = reachable_box(veh, x0[v], duration);
        continue;
      }
      box = ReachBox::empty();
      for (const State<T>& x : states_[v])
        include_pose(box, veh, value_of(x[0]), value_of(x[1]), value_of(x[2]));
    }
    for (int q = 0; q < layout_->pairs; ++q) {
      const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
      auto& margins = margins_[static_cast<std::size_t>(q)];
      margins = {half + swing(a), half + swing(b)};
      interacts_[static_cast<std::size_t>(q)] =
          box_distance(reach_[static_cast<std::size_t>(a)], reach_[static_cast<std::size_t>(b)]) <=
          margins[0] + margins[1];
      const double now =
          signed_distance(corners(x0[a][0], x0[a][1], x0[a][2], def_->vehicles[a].shape),
                          corners(x0[b][0], x0[b][1], x0[b][2], def_->vehicles[b].shape));
      auto& start = start_margins_[static_cast<std::size_t>(q)];
      start = margins;
      if (now < margins[0] + margins[1]) start = {0.5 * now, 0.5 * now};
      for (int k = 0; k < layout_->horizon; ++k) {
        const double t = (k + 0.5) * def_->ts;
        const auto ahead = [&](int v, int i) {
          const double dir = i == 0 ? std::cos(x0[v][2]) : std::sin(x0[v][2]);
          return x0[v][i] + x0[v][3] * dir * t;
        };
        double* m =
            references_[static_cast<std::size_t>(k) * static_cast<std::size_t>(layout_->pairs) +
                        static_cast<std::size_t>(q)]
                .data();
        m[0] = 0.5 * (ahead(a, 0) + ahead(b, 0));
        m[1] = 0.5 * (ahead(a, 1) + ahead(b, 1));
      }
    }
  }

  // Separator model: the 16 constraints of every pair for step k, the eight at
  // the start of the step (x_k) and the eight at its end (x_{k+1}), with the
  // step's separator.
  void separator_constraints_of_stage(int k, const T* u, T* h) const {
    for (int q = 0; q < layout_->pairs; ++q) {
      const Index base = layout_->collision_index(k, q);
      if (!pair_interacts(q)) {
        for (int j = 0; j < kSeparatorConstraintsPerPair; ++j) h[base + j] = T(0.0);
        continue;
      }
      for (int end = 0; end < 2; ++end) {
        const auto c = separator_constraints_at(k + end, k, q, u, k == 0 && end == 0);
        for (int j = 0; j < kSeparatorConstraintsPerPoint; ++j)
          h[base + end * kSeparatorConstraintsPerPoint + j] = c[j];
      }
    }
  }

  const std::array<T, 2>& normal_of(int k, int q) const {
    return normals_[static_cast<std::size_t>(k) * static_cast<std::size_t>(layout_->pairs) +
                    static_cast<std::size_t>(q)];
  }

  // The eight constraints of pair q at stage `at` (k or k+1) with step k's separator.
  std::array<T, kSeparatorConstraintsPerPoint> separator_constraints_at(int at, int k, int q,
                                                                        const T* u,
                                                                        bool first) const {
    const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
    T ca, sa, cb, sb;
    heading_trig(a, at, ca, sa);
    heading_trig(b, at, cb, sb);
    const auto& margins = first ? first_separator_margins(q) : separator_margins(q);
    return separator_constraints<T>(states_[a][at].data(), ca, sa, def_->vehicles[a].shape,
                                    states_[b][at].data(), cb, sb, def_->vehicles[b].shape,
                                    normal_of(k, q), u + layout_->separator_index(k, q),
                                    separator_reference(k, q), margins[0], margins[1]);
  }

  // Adds the gradient of the eight constraints of pair q at stage `at` with step
  // k's separator, weighted by w (8 entries): to λ of the players at `at` (to
  // scratch for a non-player, or for the measured stage 0) and to the separator.
  void add_separator_gradient_at(int at, int k, int q, const T* u, const T* w, T* grad) {
    bool any_weight = false;
    for (int j = 0; j < kSeparatorConstraintsPerPoint; ++j) any_weight |= !is_zero(w[j]);
    if (!any_weight) return;
    const GameLayout& L = *layout_;
    const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
    State<T> scratch;
    T* ga = L.is_player(a) && at > 0 ? adjoint_[a].data() : scratch.data();
    T* gb = L.is_player(b) && at > 0 ? adjoint_[b].data() : scratch.data();
    T ca, sa, cb, sb;
    heading_trig(a, at, ca, sa);
    heading_trig(b, at, cb, sb);
    const auto& margins = at == 0 ? first_separator_margins(q) : separator_margins(q);
    const Index sep = L.separator_index(k, q);
    add_separator_gradient<T>(states_[a][at].data(), ca, sa, def_->vehicles[a].shape,
                              states_[b][at].data(), cb, sb, def_->vehicles[b].shape,
                              normal_of(k, q), u + sep, separator_reference(k, q), margins[0],
                              margins[1], w, ga, gb, grad + sep);
  }

  // cos ψ and sin ψ of every stage of a vehicle, as plain numbers, for the
  // separation tests (computed once per simulation instead of once per test).
  void update_headings(int v) {
    using std::cos, std::sin;
    for (int k = 0; k <= layout_->horizon; ++k) {
      const double psi = value_of(states_[v][k][2]);
      headings_[v][k] = {cos(psi), sin(psi)};
      // Jets keep their own, with the derivative parts: the curvature products
      // evaluate road and collision terms at every stage, forward and backward.
      if constexpr (!std::is_same_v<T, double>)
        heading_jets_[v][k] = {cos(states_[v][k][2]), sin(states_[v][k][2])};
    }
  }

  // cos ψ and sin ψ of vehicle v at stage k: cached for every vehicle, the
  // players' by simulate, the obstacles' (whose trajectories do not depend on u)
  // by set_initial_states.
  void heading_trig(int v, int k, T& c, T& sn) const {
    if constexpr (std::is_same_v<T, double>) {
      c = headings_[v][k][0];
      sn = headings_[v][k][1];
    } else {
      c = heading_jets_[v][k][0];
      sn = heading_jets_[v][k][1];
    }
  }

  std::array<T, kRoadConstraintsPerVehicle> road_constraints_of(int v, int k) const {
    T c, sn;
    heading_trig(v, k, c, sn);
    return road_boundary_constraints_from_heading<T>(states_[v][k].data(), c, sn,
                                                     def_->vehicles[v].shape, def_->road);
  }

  // Exact separation test of the pair's rectangles at stage k (values only).
  bool apart(int a, int b, int k) const {
    const State<T>& xa = states_[a][k];
    const State<T>& xb = states_[b][k];
    const auto& ha = headings_[a][k];
    const auto& hb = headings_[b][k];
    return separated(value_of(xa[0]), value_of(xa[1]), ha[0], ha[1], def_->vehicles[a].shape,
                     value_of(xb[0]), value_of(xb[1]), hb[0], hb[1], def_->vehicles[b].shape,
                     def_->collision.epsilon);
  }

  void add_term_gradient(const CostTerm& term, int k, const T* u, const std::vector<double>& theta,
                         double cost_weight, T* grad) {
    const GameLayout& L = *layout_;
    const TermSupport s = support(term);
    const bool first = L.is_player(s.first), second_is_player = L.is_player(s.second);
    if (!first && !second_is_player) return;
    const int second = s.second >= 0 ? s.second : s.first;
    // Gradients w.r.t. the two states land in λ directly; an obstacle's (or an
    // unused second state's) go to scratch.
    State<T> scratch_a, scratch_b;
    T* ga = first ? adjoint_[s.first].data() : scratch_a.data();
    T* gb = second_is_player ? adjoint_[second].data() : scratch_b.data();
    T scratch_u[kMaxInputSize];
    T* gu = first ? grad + L.input_index(s.first, k) : scratch_u;
    add_feature_gradient<T>(term, states_[s.first][k + 1].data(), states_[second][k + 1].data(),
                            input(u, s.first, k), def_->vehicles[s.first].shape,
                            def_->vehicles[second].shape,
                            T(cost_weight * weight_value(weight_of(term), theta)), ga, gb, gu);
  }

  void add_road_gradient(int k, const T* y) {
    const GameLayout& L = *layout_;
    for (std::size_t r = 0; r < L.road_vehicles.size(); ++r) {
      const int veh = L.road_vehicles[r];
      if (!L.is_player(veh)) continue;
      const Index base = L.road_index(k, static_cast<int>(r));
      // Inactive constraints have zero weight (the usual case): nothing to add.
      bool any_weight = false;
      for (int j = 0; j < kRoadConstraintsPerVehicle; ++j) any_weight |= !is_zero(y[base + j]);
      if (!any_weight) continue;
      T c, sn;
      heading_trig(veh, k + 1, c, sn);
      add_road_constraint_gradient<T>(c, sn, def_->vehicles[veh].shape, y + base,
                                      adjoint_[veh].data());
    }
  }

  void add_collision_gradient(int k, const T* u, const T* v, T* grad) {
    const GameLayout& L = *layout_;
    const bool separators = def_->collision.model == CollisionModel::SeparatingHyperplane;
    for (int q = 0; q < L.pairs; ++q) {
      const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
      if (!L.is_player(a) && !L.is_player(b)) continue;
      const Index base = L.collision_index(k, q);
      if (separators) {
        if (!pair_interacts(q)) continue;  // its constraints are 0 in this solve
        // What seeds λ_{k+1}: the end of step k and the start of step k + 1 (both
        // at x_{k+1}); at k = 0 also the start of step 0 (at the measured states,
        // for its separator only).
        constexpr int kPoint = kSeparatorConstraintsPerPoint;
        add_separator_gradient_at(k + 1, k, q, u, v + base + kPoint, grad);
        if (k + 1 < L.horizon)
          add_separator_gradient_at(k + 1, k + 1, q, u, v + L.collision_index(k + 1, q), grad);
        if (k == 0) add_separator_gradient_at(0, 0, q, u, v + base, grad);
        continue;
      }
      bool any_weight = false;
      for (int j = 0; j < L.constraints_per_pair; ++j) any_weight |= !is_zero(v[base + j]);
      if (!any_weight) continue;
      const bool obca = def_->collision.model == CollisionModel::DualObca;
      // Product form, apart (the usual case): every constraint and its gradient is 0.
      if (!obca && apart(a, b, k + 1)) continue;
      const State<T>& xa = states_[a][k + 1];
      const State<T>& xb = states_[b][k + 1];
      State<T> scratch;
      T* ga = L.is_player(a) ? adjoint_[a].data() : scratch.data();
      T* gb = L.is_player(b) ? adjoint_[b].data() : scratch.data();
      T ca, sa, cb, sb;
      heading_trig(a, k + 1, ca, sa);
      heading_trig(b, k + 1, cb, sb);
      if (obca) {
        const Index sep = L.separator_index(k, q);
        add_obca_gradient<T>(xa.data(), ca, sa, def_->vehicles[a].shape, xb.data(), cb, sb,
                             def_->vehicles[b].shape, u + sep,
                             def_->collision.margin + def_->collision.tolerance_allowance, v + base,
                             ga, gb, grad + sep);
        continue;
      }
      // Closed-form gradients, each constraint on its own (most are zero).
      for (int j = 0; j < kCollisionConstraintsPerPair; ++j) {
        const T& w = v[base + j];
        if (is_zero(w)) continue;
        pair_collision_constraint_gradient<T>(j, xa.data(), ca, sa, def_->vehicles[a].shape,
                                              xb.data(), cb, sb, def_->vehicles[b].shape,
                                              def_->collision, w, ga, gb);
      }
    }
  }

  std::shared_ptr<const GameDefinition> def_;
  std::shared_ptr<const GameLayout> layout_;
  std::vector<std::vector<State<T>>> states_;  // [vehicle][k], k = 0..N
  std::vector<std::array<T, 2>> held_;
  std::vector<State<T>> adjoint_;                  // λ per vehicle
  std::vector<std::vector<Rk4Stages<T>>> stages_;  // RK4 stage points of the players' steps
  std::vector<std::vector<std::array<double, 2>>> headings_;  // (cos ψ, sin ψ) [vehicle][k]
  std::vector<std::vector<std::array<T, 2>>> heading_jets_;   // the same on Jets (T ≠ double)
  // Separator model: (D_A, D_B) per pair, the same at the measured states, and m
  // per step and pair ([k·pairs + q]).
  std::vector<std::array<double, 2>> margins_, start_margins_, references_;
  // Separator model: n = (cos φ, sin φ) of every step and pair ([k·pairs + q]), by simulate.
  std::vector<std::array<T, 2>> normals_;
  std::vector<char> interacts_;  // per pair: can come within its margins (pair_interacts)
  // Per vehicle, where it can be over the horizon: update_separator_data's scratch,
  // sized once so that a solve's set_initial_states does not allocate.
  std::vector<ReachBox> reach_;
};

}  // namespace gpgstack::game
