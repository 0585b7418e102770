#include "gpgstack/game/gpg_problem.hpp"

#include "gpgstack/game/jet.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gpgstack::game {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

GpgProblem::GpgProblem(GameDefinition definition) : def_(std::move(definition)) {
  const int nv = static_cast<int>(def_.vehicles.size());
  const int n_steps = def_.horizon;
  if (n_steps < 1) throw std::invalid_argument("game: horizon must be >= 1");
  if (!(def_.ts > 0)) throw std::invalid_argument("game: sampling time ts must be > 0");
  player_of_vehicle_.assign(nv, -1);
  Index n = 0;
  for (std::size_t p = 0; p < def_.players.size(); ++p) {
    const int v = def_.players[p];
    if (v < 0 || v >= nv) throw std::invalid_argument("game: player index out of range");
    player_of_vehicle_[v] = static_cast<int>(p);
    offsets_.push_back(n);
    input_sizes_.push_back(input_size(def_.vehicles[v].dynamics));
    n += static_cast<Index>(input_sizes_.back()) * n_steps;
  }
  input_box_ = {Vec(n), Vec(n)};
  for (std::size_t p = 0; p < def_.players.size(); ++p) {
    const Vehicle& veh = def_.vehicles[def_.players[p]];
    const int nu = input_sizes_[p];
    if (static_cast<int>(veh.input_lower.size()) != nu ||
        static_cast<int>(veh.input_upper.size()) != nu)
      throw std::invalid_argument("game: vehicle '" + veh.name + "' needs " + std::to_string(nu) +
                                  " input bounds");
    for (int k = 0; k < n_steps; ++k)
      for (int i = 0; i < nu; ++i) {
        input_box_.lower[offsets_[p] + k * nu + i] = veh.input_lower[i];
        input_box_.upper[offsets_[p] + k * nu + i] = veh.input_upper[i];
      }
  }
  for (int v = 0; v < nv; ++v)
    if (def_.vehicles[v].road_boundary) road_vehicles_.push_back(v);
  const Index m = static_cast<Index>(road_vehicles_.size()) * kRoadConstraintsPerVehicle * n_steps;
  const Index p = static_cast<Index>(def_.collision_pairs.size()) * kCollisionConstraintsPerPair *
                  n_steps;
  dims_ = {n, m, p};
  road_box_ = {Vec::Zero(m), Vec::Constant(m, kInf)};

  theta_ = def_.parameter_values();
  held_inputs_.assign(nv, Eigen::Vector2d::Zero());
  states_.assign(nv, std::vector<Eigen::Vector4d>(n_steps + 1, Eigen::Vector4d::Zero()));
  adjoint_.assign(nv, Eigen::Vector4d::Zero());
  simulated_u_.resize(n);
  zeros_m_ = Vec::Zero(m);
  zeros_p_ = Vec::Zero(p);
  g_work_.resize(m);
  h_work_.resize(p);
}

void GpgProblem::set_initial_states(const std::vector<Eigen::Vector4d>& states,
                                    const std::vector<Eigen::Vector2d>& held_inputs) {
  const std::size_t nv = def_.vehicles.size();
  if (states.size() != nv)
    throw std::invalid_argument("game: " + std::to_string(states.size()) +
                                " initial states given for " + std::to_string(nv) + " vehicles");
  if (!held_inputs.empty() && held_inputs.size() != nv)
    throw std::invalid_argument("game: held inputs must be given for all vehicles or none");
  for (std::size_t v = 0; v < nv; ++v) {
    if (!states[v].allFinite())
      throw std::invalid_argument("game: initial state of vehicle '" + def_.vehicles[v].name +
                                  "' is not finite");
    states_[v][0] = states[v];
    held_inputs_[v] = held_inputs.empty() ? Eigen::Vector2d::Zero() : held_inputs[v];
    if (player_of_vehicle_[v] >= 0) continue;
    // Obstacles: their prediction does not depend on u.
    const Vehicle& veh = def_.vehicles[v];
    for (int k = 0; k < def_.horizon; ++k)
      states_[v][k + 1] = rk4_step<double>(veh.dynamics, veh.dynamics_parameters, def_.ts,
                                           states_[v][k], held_inputs_[v].data());
  }
  simulated_ = false;
}

void GpgProblem::set_parameters(const std::vector<double>& theta) {
  if (theta.size() != def_.parameters.size())
    throw std::invalid_argument("game: " + std::to_string(theta.size()) + " parameters given, " +
                                std::to_string(def_.parameters.size()) + " expected");
  for (std::size_t i = 0; i < theta.size(); ++i)
    if (!std::isfinite(theta[i]))
      throw std::invalid_argument("game: parameter '" + def_.parameters[i].name + "' is not finite");
  theta_ = theta;
}

GpgProblem::Index GpgProblem::road_constraint_index(int k, int r) const {
  return (static_cast<Index>(k) * static_cast<Index>(road_vehicles_.size()) + r) *
         kRoadConstraintsPerVehicle;
}

GpgProblem::Index GpgProblem::collision_constraint_index(int k, int q) const {
  return (static_cast<Index>(k) * static_cast<Index>(def_.collision_pairs.size()) + q) *
         kCollisionConstraintsPerPair;
}

const double* GpgProblem::input_ptr(crvec u, int vehicle, int k) const {
  const int p = player_of_vehicle_[vehicle];
  if (p < 0) return held_inputs_[vehicle].data();
  return u.data() + offsets_[p] + static_cast<Index>(k) * input_sizes_[p];
}

void GpgProblem::simulate(crvec u) {
  if (simulated_ && u == simulated_u_) return;
  for (std::size_t p = 0; p < def_.players.size(); ++p) {
    const int v = def_.players[p];
    const Vehicle& veh = def_.vehicles[v];
    for (int k = 0; k < def_.horizon; ++k)
      states_[v][k + 1] = rk4_step<double>(veh.dynamics, veh.dynamics_parameters, def_.ts,
                                           states_[v][k], input_ptr(u, v, k));
  }
  simulated_u_ = u;
  simulated_ = true;
}

double GpgProblem::stage_cost(int k, crvec u, int only_player) const {
  return game::stage_cost(
      def_, theta_, [&](int v) { return states_[v][k + 1].data(); },
      [&](int v) { return input_ptr(u, v, k); }, only_player);
}

void GpgProblem::road_constraints(int k, rvec g) const {
  for (std::size_t r = 0; r < road_vehicles_.size(); ++r) {
    const int v = road_vehicles_[r];
    const auto c =
        road_boundary_constraints<double>(states_[v][k + 1].data(), def_.vehicles[v].shape, def_.road);
    const Index base = road_constraint_index(k, static_cast<int>(r));
    for (int j = 0; j < kRoadConstraintsPerVehicle; ++j) g[base + j] = c[j];
  }
}

void GpgProblem::collision_constraints(int k, rvec h) const {
  for (std::size_t q = 0; q < def_.collision_pairs.size(); ++q) {
    const auto [a, b] = def_.collision_pairs[q];
    const auto c = pair_collision_constraints<double>(states_[a][k + 1].data(),
                                                      def_.vehicles[a].shape,
                                                      states_[b][k + 1].data(),
                                                      def_.vehicles[b].shape, def_.collision);
    const Index base = collision_constraint_index(k, static_cast<int>(q));
    for (int j = 0; j < kCollisionConstraintsPerPair; ++j) h[base + j] = c[j];
  }
}

double GpgProblem::eval_f_g_h(crvec u, rvec g, rvec h) {
  simulate(u);
  double f = 0;
  for (int k = 0; k < def_.horizon; ++k) {
    f += stage_cost(k, u, -1);
    if (dims_.m > 0) road_constraints(k, g);
    if (dims_.p > 0) collision_constraints(k, h);
  }
  return f;
}

double GpgProblem::eval_f(crvec u) { return eval_f_g_h(u, g_work_, h_work_); }
void GpgProblem::eval_g(crvec u, rvec g) { eval_f_g_h(u, g, h_work_); }
void GpgProblem::eval_h(crvec u, rvec h) { eval_f_g_h(u, g_work_, h); }

void GpgProblem::eval_grad_f(crvec u, rvec grad) { adjoint_sweep(u, 1.0, nullptr, nullptr, grad); }
void GpgProblem::eval_grad_g_prod(crvec u, crvec y, rvec out) {
  adjoint_sweep(u, 0.0, y.data(), nullptr, out);
}
void GpgProblem::eval_grad_h_prod(crvec u, crvec v, rvec out) {
  adjoint_sweep(u, 0.0, nullptr, v.data(), out);
}
void GpgProblem::eval_grad_lagrangian(crvec u, crvec y, crvec v, rvec grad, rvec) {
  adjoint_sweep(u, 1.0, dims_.m > 0 ? y.data() : nullptr, dims_.p > 0 ? v.data() : nullptr, grad);
}

void GpgProblem::adjoint_sweep(crvec u, double cost_weight, const double* y, const double* v,
                               rvec grad) {
  simulate(u);
  grad.setZero();
  for (Eigen::Vector4d& l : adjoint_) l.setZero();
  auto is_player = [&](int vehicle) { return vehicle >= 0 && player_of_vehicle_[vehicle] >= 0; };
  auto input_index = [&](int vehicle, int k) {
    const int p = player_of_vehicle_[vehicle];
    return offsets_[p] + static_cast<Index>(k) * input_sizes_[p];
  };

  for (int k = def_.horizon - 1; k >= 0; --k) {
    // 1. Stage-k terms, all evaluated at x_{k+1}: their gradients seed λ_{k+1}.
    if (cost_weight != 0) {
      using J = Jet<double, 2 * kStateSize + kMaxInputSize>;
      auto add = [&](const CostTerm& term) {
        const TermSupport s = support(term);
        if (!is_player(s.first) && !is_player(s.second)) return;
        J xa[kStateSize], xb[kStateSize], uj[kMaxInputSize];
        const int second = s.second >= 0 ? s.second : s.first;
        for (int i = 0; i < kStateSize; ++i) {
          xa[i] = J(states_[s.first][k + 1][i], i);
          xb[i] = J(states_[second][k + 1][i], kStateSize + i);
        }
        const double* u_first = input_ptr(u, s.first, k);
        const int nu = input_size(def_.vehicles[s.first].dynamics);
        for (int i = 0; i < nu; ++i) uj[i] = J(u_first[i], 2 * kStateSize + i);
        const J phi = feature<J>(term, xa, xb, uj, def_.vehicles[s.first].shape,
                                 def_.vehicles[second].shape);
        const double w = cost_weight * weight_value(weight_of(term), theta_);
        if (is_player(s.first)) {
          for (int i = 0; i < kStateSize; ++i) adjoint_[s.first][i] += w * phi.v[i];
          const Index base = input_index(s.first, k);
          for (int i = 0; i < nu; ++i) grad[base + i] += w * phi.v[2 * kStateSize + i];
        }
        if (s.second >= 0 && is_player(s.second))
          for (int i = 0; i < kStateSize; ++i) adjoint_[s.second][i] += w * phi.v[kStateSize + i];
      };
      for (const auto& [owner, term] : def_.private_terms) add(term);
      for (const CostTerm& term : def_.shared_terms) add(term);
    }
    if (y != nullptr) {
      using J = Jet<double, 3>;
      for (std::size_t r = 0; r < road_vehicles_.size(); ++r) {
        const int veh = road_vehicles_[r];
        if (!is_player(veh)) continue;
        const Index base = road_constraint_index(k, static_cast<int>(r));
        const Eigen::Vector4d& x = states_[veh][k + 1];
        const J xj[3] = {J(x[0], 0), J(x[1], 1), J(x[2], 2)};
        const auto c = road_boundary_constraints<J>(xj, def_.vehicles[veh].shape, def_.road);
        for (int j = 0; j < kRoadConstraintsPerVehicle; ++j)
          for (int i = 0; i < 3; ++i) adjoint_[veh][i] += y[base + j] * c[j].v[i];
      }
    }
    if (v != nullptr) {
      using J = Jet<double, 6>;
      for (std::size_t q = 0; q < def_.collision_pairs.size(); ++q) {
        const auto [a, b] = def_.collision_pairs[q];
        const Index base = collision_constraint_index(k, static_cast<int>(q));
        bool any_weight = false;
        for (int j = 0; j < kCollisionConstraintsPerPair; ++j) any_weight |= v[base + j] != 0;
        if (!any_weight || (!is_player(a) && !is_player(b))) continue;
        const Eigen::Vector4d& xa = states_[a][k + 1];
        const Eigen::Vector4d& xb = states_[b][k + 1];
        // Outside each other (the usual case) every constraint and its gradient is 0:
        // skip the Jet evaluation.
        const auto plain = pair_collision_constraints<double>(
            xa.data(), def_.vehicles[a].shape, xb.data(), def_.vehicles[b].shape, def_.collision);
        bool any_active = false;
        for (double c : plain) any_active |= c != 0;
        if (!any_active) continue;
        const J ja[3] = {J(xa[0], 0), J(xa[1], 1), J(xa[2], 2)};
        const J jb[3] = {J(xb[0], 3), J(xb[1], 4), J(xb[2], 5)};
        const auto c = pair_collision_constraints<J>(ja, def_.vehicles[a].shape, jb,
                                                     def_.vehicles[b].shape, def_.collision);
        for (int j = 0; j < kCollisionConstraintsPerPair; ++j) {
          const double w = v[base + j];
          if (w == 0) continue;
          if (is_player(a))
            for (int i = 0; i < 3; ++i) adjoint_[a][i] += w * c[j].v[i];
          if (is_player(b))
            for (int i = 0; i < 3; ++i) adjoint_[b][i] += w * c[j].v[3 + i];
        }
      }
    }
    // 2. Through the step x_{k+1} = F(x_k, u_k): ∇_{u_k} += Bᵀλ_{k+1}, λ_k = Aᵀλ_{k+1}.
    for (std::size_t p = 0; p < def_.players.size(); ++p) {
      const int veh = def_.players[p];
      const Vehicle& vd = def_.vehicles[veh];
      const LinearizedStep step = linearized_rk4_step(vd.dynamics, vd.dynamics_parameters, def_.ts,
                                                      states_[veh][k], input_ptr(u, veh, k));
      const Index base = input_index(veh, k);
      for (int i = 0; i < input_sizes_[p]; ++i) grad[base + i] += step.B.col(i).dot(adjoint_[veh]);
      adjoint_[veh] = step.A.transpose() * adjoint_[veh];
    }
  }
}

const std::vector<Eigen::Vector4d>& GpgProblem::trajectory(crvec u, int vehicle) {
  simulate(u);
  return states_[vehicle];
}

double GpgProblem::player_cost(crvec u, int player) {
  simulate(u);
  double cost = 0;
  for (int k = 0; k < def_.horizon; ++k) cost += stage_cost(k, u, player);
  return cost;
}

}  // namespace gpgstack::game
