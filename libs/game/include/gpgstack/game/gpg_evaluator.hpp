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
#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/cost_terms.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/game/game_layout.hpp"
#include "gpgstack/game/jet.hpp"
#include "gpgstack/game/road.hpp"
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
  void collision_constraints(int k, T* h) const {
    for (int q = 0; q < layout_->pairs; ++q) {
      const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
      const Index base = layout_->collision_index(k, q);
      if (apart(a, b, k + 1)) {
        for (int j = 0; j < kCollisionConstraintsPerPair; ++j) h[base + j] = T(0.0);
        continue;
      }
      const auto c = pair_collision_constraints<T>(
          states_[a][k + 1].data(), def_->vehicles[a].shape, states_[b][k + 1].data(),
          def_->vehicles[b].shape, def_->collision);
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
      if (v != nullptr) add_collision_gradient(k, v);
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
  // cos ψ and sin ψ of every stage of a vehicle, as plain numbers, for the
  // separation tests (computed once per simulation instead of once per test).
  void update_headings(int v) {
    using std::cos, std::sin;
    for (int k = 0; k <= layout_->horizon; ++k) {
      const double psi = value_of(states_[v][k][2]);
      headings_[v][k] = {cos(psi), sin(psi)};
    }
  }

  // cos ψ and sin ψ of vehicle v at stage k: cached for the players' double
  // trajectories, computed otherwise (Jets need their derivative parts).
  void heading_trig(int v, int k, T& c, T& sn) const {
    using std::cos, std::sin;
    if constexpr (std::is_same_v<T, double>) {
      if (layout_->is_player(v)) {
        c = headings_[v][k][0];
        sn = headings_[v][k][1];
        return;
      }
    }
    c = cos(states_[v][k][2]);
    sn = sin(states_[v][k][2]);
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
      for (int j = 0; j < kRoadConstraintsPerVehicle; ++j) any_weight |= value_of(y[base + j]) != 0;
      if (!any_weight) continue;
      T c, sn;
      heading_trig(veh, k + 1, c, sn);
      add_road_constraint_gradient<T>(c, sn, def_->vehicles[veh].shape, y + base,
                                      adjoint_[veh].data());
    }
  }

  void add_collision_gradient(int k, const T* v) {
    const GameLayout& L = *layout_;
    for (int q = 0; q < L.pairs; ++q) {
      const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
      if (!L.is_player(a) && !L.is_player(b)) continue;
      const Index base = L.collision_index(k, q);
      bool any_weight = false;
      for (int j = 0; j < kCollisionConstraintsPerPair; ++j)
        any_weight |= value_of(v[base + j]) != 0;
      if (!any_weight) continue;
      // Apart (the usual case) every constraint and its gradient is 0: skip the Jets.
      if (apart(a, b, k + 1)) continue;
      const State<T>& xa = states_[a][k + 1];
      const State<T>& xb = states_[b][k + 1];
      // Closed-form gradients, each constraint on its own (most are zero).
      State<T> scratch;
      T* ga = L.is_player(a) ? adjoint_[a].data() : scratch.data();
      T* gb = L.is_player(b) ? adjoint_[b].data() : scratch.data();
      for (int j = 0; j < kCollisionConstraintsPerPair; ++j) {
        const T& w = v[base + j];
        if (value_of(w) == 0) continue;
        pair_collision_constraint_gradient<T>(j, xa.data(), def_->vehicles[a].shape, xb.data(),
                                              def_->vehicles[b].shape, def_->collision, w, ga, gb);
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
};

}  // namespace gpgstack::game
