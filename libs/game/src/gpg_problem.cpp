#include "gpgstack/game/gpg_problem.hpp"

#include "gpgstack/game/separation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gpgstack::game {

GpgProblem::GpgProblem(GameDefinition definition)
    : def_(std::make_shared<const GameDefinition>(std::move(definition))),
      layout_(std::make_shared<const GameLayout>(*def_)),
      eval_(def_, layout_),
      dual_(def_, layout_) {
  const Index n = layout_->dims.n, m = layout_->dims.m, p = layout_->dims.p;
  box_ = layout_->variable_box;
  road_box_ = {Vec::Zero(m), Vec::Constant(m, std::numeric_limits<double>::infinity())};
  theta_ = def_->parameter_values();
  const std::size_t nv = def_->vehicles.size();
  initial_states_.assign(nv, Eigen::Vector4d::Zero());
  held_inputs_.assign(nv, Eigen::Vector2d::Zero());
  eval_.set_initial_states(initial_states_, held_inputs_);
  dual_.set_initial_states(initial_states_, held_inputs_);
  simulated_u_.resize(n);
  g_work_.resize(m);
  h_work_.resize(p);
  u_dual_.resize(static_cast<std::size_t>(n));
  grad_dual_.resize(static_cast<std::size_t>(n));
  g_dual_.resize(static_cast<std::size_t>(m));
  h_dual_.resize(static_cast<std::size_t>(p));
  jacobian_g_v_.resize(m);
  jacobian_h_v_.resize(p);
}

void GpgProblem::set_initial_states(const std::vector<Eigen::Vector4d>& states,
                                    const std::vector<Eigen::Vector2d>& held_inputs) {
  const std::size_t nv = def_->vehicles.size();
  if (states.size() != nv)
    throw std::invalid_argument("game: " + std::to_string(states.size()) +
                                " initial states given for " + std::to_string(nv) + " vehicles");
  if (!held_inputs.empty() && held_inputs.size() != nv)
    throw std::invalid_argument("game: held inputs must be given for all vehicles or none");
  for (std::size_t v = 0; v < nv; ++v) {
    if (!states[v].allFinite())
      throw std::invalid_argument("game: initial state of vehicle '" + def_->vehicles[v].name +
                                  "' is not finite");
    if (!held_inputs.empty() && !held_inputs[v].allFinite())
      throw std::invalid_argument("game: held input of vehicle '" + def_->vehicles[v].name +
                                  "' is not finite");
  }
  initial_states_ = states;
  if (held_inputs.empty()) {
    for (auto& h : held_inputs_) h.setZero();
  } else {
    held_inputs_ = held_inputs;
  }
  eval_.set_initial_states(initial_states_, held_inputs_);
  dual_.set_initial_states(initial_states_, held_inputs_);
  simulated_ = false;
}

void GpgProblem::set_parameters(const std::vector<double>& theta) {
  if (theta.size() != def_->parameters.size())
    throw std::invalid_argument("game: " + std::to_string(theta.size()) + " parameters given, " +
                                std::to_string(def_->parameters.size()) + " expected");
  for (std::size_t i = 0; i < theta.size(); ++i)
    if (!std::isfinite(theta[i]))
      throw std::invalid_argument("game: parameter '" + def_->parameters[i].name +
                                  "' is not finite");
  theta_ = theta;
}

void GpgProblem::simulate(crvec u) {
  if (simulated_ && u == simulated_u_) return;
  eval_.simulate(u.data());
  simulated_u_ = u;
  simulated_ = true;
}

double GpgProblem::eval_f_g_h(crvec u, rvec g, rvec h) {
  simulate(u);
  double f = 0;
  for (int k = 0; k < def_->horizon; ++k) {
    f += eval_.stage_cost(k, u.data(), theta_, -1);
    if (layout_->dims.m > 0) eval_.road_constraints(k, g.data());
    if (layout_->dims.p > 0) eval_.collision_constraints(k, u.data(), h.data());
  }
  return f;
}

double GpgProblem::eval_f(crvec u) { return eval_f_g_h(u, g_work_, h_work_); }
void GpgProblem::eval_g(crvec u, rvec g) { eval_f_g_h(u, g, h_work_); }
void GpgProblem::eval_h(crvec u, rvec h) { eval_f_g_h(u, g_work_, h); }

void GpgProblem::eval_grad_f(crvec u, rvec grad) {
  simulate(u);
  eval_.adjoint(u.data(), theta_, 1.0, nullptr, nullptr, grad.data());
}
void GpgProblem::eval_grad_g_prod(crvec u, crvec y, rvec out) {
  simulate(u);
  eval_.adjoint(u.data(), theta_, 0.0, y.data(), nullptr, out.data());
}
void GpgProblem::eval_grad_h_prod(crvec u, crvec v, rvec out) {
  simulate(u);
  eval_.adjoint(u.data(), theta_, 0.0, nullptr, v.data(), out.data());
}
void GpgProblem::eval_grad_lagrangian(crvec u, crvec y, crvec v, rvec grad, rvec) {
  simulate(u);
  eval_.adjoint(u.data(), theta_, 1.0, layout_->dims.m > 0 ? y.data() : nullptr,
                layout_->dims.p > 0 ? v.data() : nullptr, grad.data());
}

void GpgProblem::eval_gauss_newton_prod(crvec u, crvec v, crvec w_g, crvec w_h, rvec out) {
  const Index n = layout_->dims.n, m = layout_->dims.m, p = layout_->dims.p;
  // Forward over reverse along v: the dual parts of the constraints are J·v, those
  // of the potential's gradient ∇²P·v.
  for (Index i = 0; i < n; ++i) {
    Dual& d = u_dual_[static_cast<std::size_t>(i)];
    d = Dual(u[i]);
    d.v[0] = v[i];
  }
  dual_.simulate(u_dual_.data());
  for (int k = 0; k < def_->horizon; ++k) {
    if (m > 0) dual_.road_constraints(k, g_dual_.data());
    if (p > 0) dual_.collision_constraints(k, u_dual_.data(), h_dual_.data());
  }
  // J·v, kept: the dual arrays are reused below as the seeded multipliers.
  for (Index j = 0; j < m; ++j) jacobian_g_v_[j] = g_dual_[static_cast<std::size_t>(j)].v[0];
  for (Index j = 0; j < p; ++j) jacobian_h_v_[j] = h_dual_[static_cast<std::size_t>(j)].v[0];
  // One reverse sweep on the duals with the constraint weights w∘J·v seeded as
  // derivatives of zero multipliers: its dual part is
  //   d/dε [∇P + J_gᵀ(ε·w_g∘J_g·v) + J_hᵀ(ε·w_h∘J_h·v)](u + εv)
  //   = ∇²P·v + J_gᵀ(w_g∘J_g·v) + J_hᵀ(w_h∘J_h·v),
  // the constraints' own curvature dropping out with the zero values.
  for (Index j = 0; j < m; ++j) {
    Dual& d = g_dual_[static_cast<std::size_t>(j)];
    d = Dual(0.0);
    d.v[0] = w_g[j] * jacobian_g_v_[j];
  }
  for (Index j = 0; j < p; ++j) {
    Dual& d = h_dual_[static_cast<std::size_t>(j)];
    d = Dual(0.0);
    d.v[0] = w_h[j] * jacobian_h_v_[j];
  }
  dual_.adjoint(u_dual_.data(), theta_, 1.0, m > 0 ? g_dual_.data() : nullptr,
                p > 0 ? h_dual_.data() : nullptr, grad_dual_.data());
  for (Index i = 0; i < n; ++i) out[i] = grad_dual_[static_cast<std::size_t>(i)].v[0];
}

void GpgProblem::initialize_separators(rvec u) {
  const GameLayout& L = *layout_;
  if (L.separator_variables == 0) return;
  simulate(u);  // the separators do not move the vehicles
  for (int k = 0; k < def_->horizon; ++k)
    for (int q = 0; q < L.pairs; ++q) {
      const auto [a, b] = def_->collision_pairs[static_cast<std::size_t>(q)];
      const State<double>& xa = eval_.state(a, k + 1);
      const State<double>& xb = eval_.state(b, k + 1);
      const SeparatingAxis axis =
          best_separating_axis(corners(xa[0], xa[1], xa[2], def_->vehicles[a].shape),
                               corners(xb[0], xb[1], xb[2], def_->vehicles[b].shape));
      const Index at = L.separator_index(k, q);
      if (def_->collision.model == CollisionModel::DualObca) {
        // λ_X with A_Xᵀλ_X = ±n: ℓ_A = R_Aᵀn, ℓ_B = −R_Bᵀn, split into ±parts.
        const auto duals = [&](const State<double>& x, double sign, Index out) {
          const double c = std::cos(x[2]), s = std::sin(x[2]);
          const double lx = sign * (c * axis.normal.x() + s * axis.normal.y());
          const double ly = sign * (-s * axis.normal.x() + c * axis.normal.y());
          u[out] = std::max(lx, 0.0);
          u[out + 1] = std::max(-lx, 0.0);
          u[out + 2] = std::max(ly, 0.0);
          u[out + 3] = std::max(-ly, 0.0);
        };
        duals(xa, 1.0, at);
        duals(xb, -1.0, at + 4);
        continue;
      }
      const double* ref = eval_.separator_reference(k, q);
      const double mid = axis.normal.dot(Point<double>(ref[0], ref[1]));
      u[at] = std::atan2(axis.normal.y(), axis.normal.x());
      u[at + 1] = axis.offset - mid;
    }
  simulated_ = false;  // u changed
}

void GpgProblem::hold_separator_sides(crvec u, double half_width) {
  const GameLayout& L = *layout_;
  if (def_->collision.model != CollisionModel::SeparatingHyperplane) return;
  if (!(half_width > 0.0) || !std::isfinite(half_width))
    throw std::invalid_argument("game: separator half width " + std::to_string(half_width) +
                                " rad must be positive and finite");
  for (int k = 0; k < def_->horizon; ++k)
    for (int q = 0; q < L.pairs; ++q) {
      const Index at = L.separator_index(k, q);
      box_.lower[at] = u[at] - half_width;
      box_.upper[at] = u[at] + half_width;
    }
}

void GpgProblem::release_separator_sides() {
  // Copies into the same sizes: no allocation.
  box_.lower = layout_->variable_box.lower;
  box_.upper = layout_->variable_box.upper;
}

const std::vector<Eigen::Vector4d>& GpgProblem::trajectory(crvec u, int vehicle) {
  simulate(u);
  return eval_.trajectory(vehicle);
}

double GpgProblem::player_cost(crvec u, int player) {
  simulate(u);
  double cost = 0;
  for (int k = 0; k < def_->horizon; ++k) cost += eval_.stage_cost(k, u.data(), theta_, player);
  return cost;
}

}  // namespace gpgstack::game
