#include "gpgstack/learning/kkt_learning_problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gpgstack::learning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Observation make_observation(const game::GpgProblem& car, const solver::AlmIterate& solution,
                             const std::vector<Eigen::Vector2d>& applied) {
  const game::GameDefinition& def = car.definition();
  if (applied.size() != def.vehicles.size())
    throw std::invalid_argument("learning: applied inputs needed for every vehicle");
  Observation obs;
  obs.states = car.initial_states();
  obs.held_inputs = car.held_inputs();
  Index count = 0;
  for (std::size_t p = 0; p < def.players.size(); ++p)
    count += car.input_count(static_cast<int>(p));
  obs.applied_first_inputs.resize(count);
  Index at = 0;
  for (std::size_t p = 0; p < def.players.size(); ++p)
    for (int i = 0; i < car.input_count(static_cast<int>(p)); ++i)
      obs.applied_first_inputs[at++] = applied[static_cast<std::size_t>(def.players[p])][i];
  obs.collision_penalties = solution.sigma_penalty;
  obs.plan = solution.x;
  obs.road_multipliers = solution.y;
  return obs;
}

std::string KktLearningProblem::Options::check(std::size_t parameter_count) const {
  if (observations < 1)
    return "learning.observations = " + std::to_string(observations) + " is out of range: >= 1";
  if (!(regularization >= 0) || !std::isfinite(regularization))
    return "learning.regularization must be finite and >= 0";
  if (!(constraint_scale > 0) || !std::isfinite(constraint_scale))
    return "learning.constraint_scale must be finite and > 0";
  if (learned.empty()) return "learning.learned: no parameter to learn";
  for (std::size_t j = 0; j < learned.size(); ++j) {
    if (learned[j] < 0 || static_cast<std::size_t>(learned[j]) >= parameter_count)
      return "learning.learned[" + std::to_string(j) + "] = " + std::to_string(learned[j]) +
             " is not a parameter index (θ has " + std::to_string(parameter_count) + ")";
    for (std::size_t i = 0; i < j; ++i)
      if (learned[i] == learned[j])
        return "learning.learned[" + std::to_string(j) + "]: parameter " +
               std::to_string(learned[j]) + " is listed twice";
  }
  return {};
}

KktLearningProblem::KktLearningProblem(std::shared_ptr<const game::GameDefinition> def,
                                       std::shared_ptr<const game::GameLayout> layout,
                                       Options options)
    : def_(std::move(def)), layout_(std::move(layout)), options_(std::move(options)) {
  if (const std::string err = options_.check(def_->parameters.size()); !err.empty())
    throw std::invalid_argument(err);
  const int observations = options_.observations;

  const solver::ProblemDimensions game = layout_->dims;
  std::vector<bool> observed(static_cast<std::size_t>(game.n), false);
  for (std::size_t p = 0; p < def_->players.size(); ++p)
    for (int i = 0; i < layout_->input_sizes[p]; ++i) {
      first_stage_.push_back(layout_->input_offsets[p] + i);
      observed[static_cast<std::size_t>(first_stage_.back())] = true;
    }
  for (Index i = 0; i < game.n; ++i)
    if (!observed[static_cast<std::size_t>(i)]) free_.push_back(i);
  n_free_ = static_cast<Index>(free_.size());

  const Index n_theta = static_cast<Index>(options_.learned.size());
  const Index block = n_free_ + game.m + game.n;
  const Index c_block = 2 * game.m + game.n;
  dims_ = {n_theta + observations * block, observations * c_block, 0};

  // The completion keeps the game's input box; θ, μ, μb ≥ 0.
  inputs_ = &layout_->variable_box;
  bounded_.resize(static_cast<std::size_t>(game.n));
  for (Index i = 0; i < game.n; ++i)
    bounded_[static_cast<std::size_t>(i)] =
        std::isfinite(inputs_->lower[i]) && std::isfinite(inputs_->upper[i]);
  z_box_ = {Vec::Zero(dims_.n), Vec::Constant(dims_.n, kInf)};  // θ, μ, μb ≥ 0
  c_box_ = {Vec::Zero(dims_.m), Vec::Zero(dims_.m)};
  for (int l = 0; l < observations; ++l) {
    const Index zb = n_theta + l * block;
    for (Index j = 0; j < n_free_; ++j) {
      z_box_.lower[zb + j] = inputs_->lower[free_[j]];
      z_box_.upper[zb + j] = inputs_->upper[free_[j]];
    }
    const Index cb = l * c_block;
    c_box_.upper.segment(cb + game.m + game.n, game.m).setConstant(kInf);  // s·h ≥ 0
    // Unbounded entries (the separators of the exact collision model) have no box
    // term: their μb stays 0.
    for (Index i = 0; i < game.n; ++i)
      if (!bounded_[static_cast<std::size_t>(i)]) z_box_.upper[zb + n_free_ + game.m + i] = 0.0;
  }

  for (int l = 0; l < observations; ++l) {
    Block b(game::GpgEvaluator<double>(def_, layout_), game::GpgEvaluator<Dual>(def_, layout_));
    b.z_offset = n_theta + l * block;
    b.u.resize(game.n);
    b.r.resize(game.n);
    b.h_coll.resize(game.p);
    b.v_coll.resize(game.p);
    b.y_road.resize(game.m);
    b.w_road.resize(game.m);
    b.h_road.resize(game.m);
    b.g_work.resize(game.n);
    b.u_d.resize(static_cast<std::size_t>(game.n));
    b.grad_d.resize(static_cast<std::size_t>(game.n));
    b.h_coll_d.resize(static_cast<std::size_t>(game.p));
    b.v_coll_d.resize(static_cast<std::size_t>(game.p));
    b.y_road_d.resize(static_cast<std::size_t>(game.m));
    b.g_road_d.resize(static_cast<std::size_t>(game.m));
    b.features_d.resize(def_->parameters.size());
    b.feature_grads.resize(game.n, n_theta);
    b.du.resize(game.n);
    b.jr_v.resize(game.n);
    b.work_n.resize(game.n);
    b.jh_du.resize(game.m);
    blocks_.push_back(std::move(b));
  }
  theta_now_ = def_->parameter_values();
  theta_work_ = theta_now_;
  g_work_.resize(dims_.m);
  residual_z_.resize(dims_.n);
  theta_shift_ = theta_now_;
  y_gauss_newton_.resize(dims_.m);
}

void KktLearningProblem::set_data(const std::vector<double>& theta_now,
                                  const std::vector<const Observation*>& obs) {
  const solver::ProblemDimensions game = layout_->dims;
  if (theta_now.size() != def_->parameters.size())
    throw std::invalid_argument("learning: θ has the wrong size");
  if (obs.size() != blocks_.size())
    throw std::invalid_argument("learning: " + std::to_string(obs.size()) +
                                " observations given, " + std::to_string(blocks_.size()) +
                                " expected");
  for (const Observation* o : obs) {
    if (o == nullptr) throw std::invalid_argument("learning: missing observation");
    if (o->states.size() != def_->vehicles.size() || o->held_inputs.size() != def_->vehicles.size())
      throw std::invalid_argument("learning: observation has states for the wrong vehicle count");
    if (o->applied_first_inputs.size() != static_cast<Index>(first_stage_.size()) ||
        o->collision_penalties.size() != game.p || o->plan.size() != game.n ||
        o->road_multipliers.size() != game.m)
      throw std::invalid_argument("learning: observation vectors have the wrong sizes");
    for (const auto& x : o->states)
      if (!x.allFinite()) throw std::invalid_argument("learning: observed state is not finite");
    if (!o->applied_first_inputs.allFinite() || !o->collision_penalties.allFinite() ||
        !o->plan.allFinite() || !o->road_multipliers.allFinite())
      throw std::invalid_argument("learning: observation is not finite");
  }
  theta_now_ = theta_now;
  residuals_valid_ = false;
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    blocks_[l].obs = obs[l];
    blocks_[l].eval.set_initial_states(obs[l]->states, obs[l]->held_inputs);
    blocks_[l].dual.set_initial_states(obs[l]->states, obs[l]->held_inputs);
  }
}

Vec KktLearningProblem::warm_start(bool negate_multipliers) const {
  const solver::ProblemDimensions game = layout_->dims;
  Vec z = Vec::Zero(dims_.n);
  for (std::size_t j = 0; j < options_.learned.size(); ++j)
    z[static_cast<Index>(j)] =
        std::max(0.0, theta_now_[static_cast<std::size_t>(options_.learned[j])]);
  for (const Block& b : blocks_) {
    // The plan of the GPG at t, without its first stage: free_ lists exactly the
    // later stages (the first-stage inputs are observed and fixed).
    for (Index j = 0; j < n_free_; ++j)
      z[b.z_offset + j] = std::clamp(b.obs->plan[free_[j]], z_box_.lower[b.z_offset + j],
                                     z_box_.upper[b.z_offset + j]);
    const double sign = negate_multipliers ? -1.0 : 1.0;
    for (Index i = 0; i < game.m; ++i)
      z[b.z_offset + n_free_ + i] = std::max(0.0, sign * b.obs->road_multipliers[i]);
  }
  return z;
}

void KktLearningProblem::fit_bound_multipliers(rvec z) {
  // With μb = 0, r_i at an input on its bound is what that bound's multiplier must
  // absorb: r_i − μb_i·hb_i'(u_i) = 0 gives μb_i = r_i / hb_i'(u_i), kept ≥ 0.
  // Inputs inside their bounds keep μb_i = 0 (complementarity).
  const solver::ProblemDimensions game = layout_->dims;
  for (Block& b : blocks_) z.segment(b.z_offset + n_free_ + game.m, game.n).setZero();
  residuals_valid_ = false;
  update_residuals(z);
  for (Block& b : blocks_) {
    for (Index i = 0; i < game.n; ++i) {
      if (!bounded_[static_cast<std::size_t>(i)]) continue;
      const double width = inputs_->upper[i] - inputs_->lower[i];
      const double slack = std::min(inputs_->upper[i] - b.u[i], b.u[i] - inputs_->lower[i]);
      if (slack > 1e-6 * std::max(1.0, width)) continue;
      const double slope = box_slope(i, b.u[i]);
      if (slope != 0) z[b.z_offset + n_free_ + game.m + i] = std::max(0.0, b.r[i] / slope);
    }
  }
  residuals_valid_ = false;
}

int KktLearningProblem::pin_inactive_multipliers(rvec z, double threshold) {
  const solver::ProblemDimensions game = layout_->dims;
  residuals_valid_ = false;
  update_residuals(z);  // h_road and u of every block at z
  int pinned = 0;
  auto decide = [&](Index k, bool inactive) {
    z_box_.upper[k] = inactive ? 0.0 : kInf;
    if (inactive) {
      z[k] = 0.0;
      ++pinned;
    }
  };
  for (Block& b : blocks_) {
    for (Index i = 0; i < game.m; ++i) decide(b.z_offset + n_free_ + i, b.h_road[i] > threshold);
    // Unbounded entries have no box term; their μb stays pinned (constructor).
    for (Index i = 0; i < game.n; ++i)
      if (bounded_[static_cast<std::size_t>(i)])
        decide(b.z_offset + n_free_ + game.m + i, box_product(i, b.u[i]) > threshold);
  }
  residuals_valid_ = false;
  return pinned;
}

std::vector<double> KktLearningProblem::parameters(crvec z) const {
  std::vector<double> theta;
  fill_theta(z, theta);
  return theta;
}

void KktLearningProblem::fill_theta(crvec z, std::vector<double>& theta) const {
  theta = theta_now_;  // same size after the first call: no allocation
  for (std::size_t j = 0; j < options_.learned.size(); ++j)
    theta[static_cast<std::size_t>(options_.learned[j])] = z[static_cast<Index>(j)];
}

void KktLearningProblem::assemble_inputs(Block& b, crvec z) const {
  for (std::size_t i = 0; i < first_stage_.size(); ++i)
    b.u[first_stage_[i]] = b.obs->applied_first_inputs[static_cast<Index>(i)];
  for (Index j = 0; j < n_free_; ++j) b.u[free_[j]] = z[b.z_offset + j];
}

double KktLearningProblem::residual(Block& b, crvec z, const std::vector<double>& theta) {
  const solver::ProblemDimensions game = layout_->dims;
  assemble_inputs(b, z);
  b.eval.simulate(b.u.data());
  for (int k = 0; k < def_->horizon; ++k) {
    b.eval.collision_constraints(k, b.u.data(), b.h_coll.data());
    b.eval.road_constraints(k, b.h_road.data());
  }
  b.v_coll = b.obs->collision_penalties.cwiseProduct(b.h_coll);
  b.y_road = -z.segment(b.z_offset + n_free_, game.m);
  b.eval.adjoint(b.u.data(), theta, 1.0, game.m > 0 ? b.y_road.data() : nullptr,
                 game.p > 0 ? b.v_coll.data() : nullptr, b.r.data());
  const auto mu_b = z.segment(b.z_offset + n_free_ + game.m, game.n);
  for (Index i = 0; i < game.n; ++i) b.r[i] -= mu_b[i] * box_slope(i, b.u[i]);
  return b.r.squaredNorm();
}

void KktLearningProblem::add_residual_gradient(Block& b, crvec z, const std::vector<double>& theta,
                                               rvec grad) {
  const solver::ProblemDimensions game = layout_->dims;
  // The dual parts below are directional derivatives along r.
  dual_sweep(b, theta, b.r);
  const auto mu_b = z.segment(b.z_offset + n_free_ + game.m, game.n);
  // ∂‖r‖²/∂u = 2·∇²L·r; the box term's second derivative is 2μb.
  for (Index j = 0; j < n_free_; ++j) {
    const Index i = free_[j];
    const double hr = b.grad_d[static_cast<std::size_t>(i)].v[0] + 2 * mu_b[i] * b.r[i];
    grad[b.z_offset + j] += 2 * hr;
  }
  // ∂‖r‖²/∂θ_j = 2·rᵀ∇Φ_j: the directional derivative of the feature sums along r.
  for (Dual& f : b.features_d) f = Dual(0.0);
  b.dual.parameter_features(b.u_d.data(), b.features_d.data());
  for (std::size_t j = 0; j < options_.learned.size(); ++j)
    grad[static_cast<Index>(j)] +=
        2 * b.features_d[static_cast<std::size_t>(options_.learned[j])].v[0];
  // ∂‖r‖²/∂μ_i = −2·rᵀ∇h_i; ∂‖r‖²/∂μb_i = −2·r_i·hb_i'(u).
  for (Index i = 0; i < game.m; ++i)
    grad[b.z_offset + n_free_ + i] += -2 * b.g_road_d[static_cast<std::size_t>(i)].v[0];
  for (Index i = 0; i < game.n; ++i)
    grad[b.z_offset + n_free_ + game.m + i] += -2 * b.r[i] * box_slope(i, b.u[i]);
}

void KktLearningProblem::dual_sweep(Block& b, const std::vector<double>& theta,
                                    const Vec& direction) {
  const solver::ProblemDimensions game = layout_->dims;
  for (Index i = 0; i < game.n; ++i) {
    b.u_d[static_cast<std::size_t>(i)] = Dual(b.u[i]);
    b.u_d[static_cast<std::size_t>(i)].v[0] = direction[i];
  }
  b.dual.simulate(b.u_d.data());
  for (int k = 0; k < def_->horizon; ++k) {
    b.dual.collision_constraints(k, b.u_d.data(), b.h_coll_d.data());
    b.dual.road_constraints(k, b.g_road_d.data());
  }
  for (Index j = 0; j < game.p; ++j)
    b.v_coll_d[static_cast<std::size_t>(j)] =
        Dual(b.obs->collision_penalties[j]) * b.h_coll_d[static_cast<std::size_t>(j)];
  for (Index i = 0; i < game.m; ++i) b.y_road_d[static_cast<std::size_t>(i)] = Dual(b.y_road[i]);
  b.dual.adjoint(b.u_d.data(), theta, 1.0, game.m > 0 ? b.y_road_d.data() : nullptr,
                 game.p > 0 ? b.v_coll_d.data() : nullptr, b.grad_d.data());
}

void KktLearningProblem::update_feature_gradients() {
  if (feature_gradients_valid_) return;
  // P is linear in θ, so ∇_uΦ_j = ∇_uP(θ + e_j) − ∇_uP(θ), each one adjoint sweep
  // over the trajectory the double evaluator holds from update_residuals.
  for (Block& b : blocks_) {
    b.eval.adjoint(b.u.data(), theta_work_, 1.0, nullptr, nullptr, b.work_n.data());
    for (std::size_t j = 0; j < options_.learned.size(); ++j) {
      theta_shift_ = theta_work_;
      theta_shift_[static_cast<std::size_t>(options_.learned[j])] += 1.0;
      b.eval.adjoint(b.u.data(), theta_shift_, 1.0, nullptr, nullptr, b.jr_v.data());
      b.feature_grads.col(static_cast<Index>(j)) = b.jr_v - b.work_n;
    }
  }
  feature_gradients_valid_ = true;
}

void KktLearningProblem::eval_gauss_newton_prod(crvec z, crvec v, crvec w_g, crvec, rvec out) {
  update_residuals(z);
  update_feature_gradients();
  const solver::ProblemDimensions game = layout_->dims;
  const Index n_theta = static_cast<Index>(options_.learned.size());
  const Index c_block = 2 * game.m + game.n;
  out.setZero();
  y_gauss_newton_.setZero();
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    Block& b = blocks_[l];
    const Index zb = b.z_offset;
    const auto mu = z.segment(zb + n_free_, game.m);
    const auto mu_b = z.segment(zb + n_free_ + game.m, game.n);
    const auto v_mu = v.segment(zb + n_free_, game.m);
    const auto v_mu_b = v.segment(zb + n_free_ + game.m, game.n);
    b.du.setZero();
    for (Index j = 0; j < n_free_; ++j) b.du[free_[j]] = v[zb + j];

    // J_r·v = ∇²_uuL·δu + Σ_j v_θj∇Φ_j − J_hᵀv_μ − hb'∘v_μb (the box term of ∇²L is 2μb).
    dual_sweep(b, theta_work_, b.du);
    for (Index i = 0; i < game.m; ++i) b.jh_du[i] = b.g_road_d[static_cast<std::size_t>(i)].v[0];
    for (Index i = 0; i < game.n; ++i)
      b.jr_v[i] = b.grad_d[static_cast<std::size_t>(i)].v[0] + 2 * mu_b[i] * b.du[i];
    b.jr_v.noalias() += b.feature_grads * v.head(n_theta);
    if (game.m > 0) {
      b.w_road = v_mu;
      b.eval.adjoint(b.u.data(), theta_work_, 0.0, b.w_road.data(), nullptr, b.work_n.data());
      b.jr_v -= b.work_n;
    }
    for (Index i = 0; i < game.n; ++i) b.jr_v[i] -= box_slope(i, b.u[i]) * v_mu_b[i];

    // 2J_rᵀ(J_r·v): the transpose of each part, along w = J_r·v.
    b.work_n = b.jr_v;
    dual_sweep(b, theta_work_, b.work_n);
    for (Index j = 0; j < n_free_; ++j) {
      const Index i = free_[j];
      out[zb + j] += 2 * (b.grad_d[static_cast<std::size_t>(i)].v[0] + 2 * mu_b[i] * b.jr_v[i]);
    }
    out.head(n_theta).noalias() += 2 * b.feature_grads.transpose() * b.jr_v;
    for (Index i = 0; i < game.m; ++i)
      out[zb + n_free_ + i] += -2 * b.g_road_d[static_cast<std::size_t>(i)].v[0];
    for (Index i = 0; i < game.n; ++i)
      out[zb + n_free_ + game.m + i] += -2 * box_slope(i, b.u[i]) * b.jr_v[i];

    // Constraints: J_gᵀ(w_g∘J_g·v), with J_g·v of s[μ∘h; μb∘hb; h].
    const Index cb = static_cast<Index>(l) * c_block;
    for (Index i = 0; i < game.m; ++i) {
      y_gauss_newton_[cb + i] =
          w_g[cb + i] * options_.constraint_scale * (mu[i] * b.jh_du[i] + b.h_road[i] * v_mu[i]);
      y_gauss_newton_[cb + game.m + game.n + i] =
          w_g[cb + game.m + game.n + i] * options_.constraint_scale * b.jh_du[i];
    }
    for (Index i = 0; i < game.n; ++i) {
      const double hb = box_product(i, b.u[i]);
      const double dhb = box_slope(i, b.u[i]);
      y_gauss_newton_[cb + game.m + i] = w_g[cb + game.m + i] * options_.constraint_scale *
                                         (mu_b[i] * dhb * b.du[i] + hb * v_mu_b[i]);
    }
    add_constraint_gradient(b, z, theta_work_, y_gauss_newton_, cb, out);
  }
  for (Index j = 0; j < n_theta; ++j) out[j] += 2 * options_.regularization * v[j];
}

void KktLearningProblem::constraints(Block& b, crvec z, rvec c, Index c_offset) const {
  const solver::ProblemDimensions game = layout_->dims;
  const auto mu = z.segment(b.z_offset + n_free_, game.m);
  const auto mu_b = z.segment(b.z_offset + n_free_ + game.m, game.n);
  for (Index i = 0; i < game.m; ++i) {
    c[c_offset + i] = options_.constraint_scale * mu[i] * b.h_road[i];
    c[c_offset + game.m + game.n + i] = options_.constraint_scale * b.h_road[i];
  }
  for (Index i = 0; i < game.n; ++i)
    c[c_offset + game.m + i] = options_.constraint_scale * mu_b[i] * box_product(i, b.u[i]);
}

void KktLearningProblem::add_constraint_gradient(Block& b, crvec z,
                                                 const std::vector<double>& theta, crvec y,
                                                 Index c_offset, rvec grad) {
  const solver::ProblemDimensions game = layout_->dims;
  const auto mu = z.segment(b.z_offset + n_free_, game.m);
  const auto mu_b = z.segment(b.z_offset + n_free_ + game.m, game.n);
  const auto y1 = y.segment(c_offset, game.m);
  const auto y2 = y.segment(c_offset + game.m, game.n);
  const auto y3 = y.segment(c_offset + game.m + game.n, game.m);
  // u: s·J_hᵀ(μ∘y1 + y3) by one adjoint sweep (the double evaluator still holds u's
  // trajectories from residual()), plus s·μb∘y2∘hb'(u).
  if (game.m > 0) {
    b.w_road = options_.constraint_scale * (mu.cwiseProduct(y1) + y3);
    b.eval.adjoint(b.u.data(), theta, 0.0, b.w_road.data(), nullptr, b.g_work.data());
  } else {
    b.g_work.setZero();
  }
  for (Index j = 0; j < n_free_; ++j) {
    const Index i = free_[j];
    grad[b.z_offset + j] +=
        b.g_work[i] + options_.constraint_scale * mu_b[i] * y2[i] * box_slope(i, b.u[i]);
  }
  for (Index i = 0; i < game.m; ++i)
    grad[b.z_offset + n_free_ + i] += options_.constraint_scale * b.h_road[i] * y1[i];
  for (Index i = 0; i < game.n; ++i)
    grad[b.z_offset + n_free_ + game.m + i] +=
        options_.constraint_scale * box_product(i, b.u[i]) * y2[i];
}

void KktLearningProblem::update_residuals(crvec z) {
  if (residuals_valid_ && z == residual_z_) return;
  fill_theta(z, theta_work_);
  residual_sum_ = 0;
  for (Block& b : blocks_) residual_sum_ += residual(b, z, theta_work_);
  residual_z_ = z;
  residuals_valid_ = true;
  feature_gradients_valid_ = false;
}

double KktLearningProblem::eval_f_g_h(crvec z, rvec g, rvec) {
  update_residuals(z);
  const Index c_block = 2 * layout_->dims.m + layout_->dims.n;
  double f = residual_sum_;
  for (std::size_t l = 0; l < blocks_.size(); ++l)
    constraints(blocks_[l], z, g, static_cast<Index>(l) * c_block);
  for (std::size_t j = 0; j < options_.learned.size(); ++j) {
    const double d =
        z[static_cast<Index>(j)] - theta_now_[static_cast<std::size_t>(options_.learned[j])];
    f += options_.regularization * d * d;
  }
  return f;
}

void KktLearningProblem::eval_grad_lagrangian(crvec z, crvec y, crvec, rvec grad, rvec) {
  // The solvers call this right after eval_f_g_h at the same z: the residuals (and
  // the trajectories in the evaluators) are reused.
  update_residuals(z);
  const Index c_block = 2 * layout_->dims.m + layout_->dims.n;
  grad.setZero();
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    Block& b = blocks_[l];
    add_residual_gradient(b, z, theta_work_, grad);
    if (y.size() > 0)
      add_constraint_gradient(b, z, theta_work_, y, static_cast<Index>(l) * c_block, grad);
  }
  for (std::size_t j = 0; j < options_.learned.size(); ++j)
    grad[static_cast<Index>(j)] +=
        2 * options_.regularization *
        (z[static_cast<Index>(j)] - theta_now_[static_cast<std::size_t>(options_.learned[j])]);
}

double KktLearningProblem::eval_f(crvec z) { return eval_f_g_h(z, g_work_, h_none_); }
void KktLearningProblem::eval_g(crvec z, rvec g) { eval_f_g_h(z, g, h_none_); }
void KktLearningProblem::eval_grad_f(crvec z, rvec grad) {
  eval_grad_lagrangian(z, Vec::Zero(0), h_none_, grad, grad);
}
void KktLearningProblem::eval_grad_g_prod(crvec z, crvec y, rvec out) {
  // The constraint part alone: J_cᵀy without the objective.
  update_residuals(z);
  const Index c_block = 2 * layout_->dims.m + layout_->dims.n;
  out.setZero();
  for (std::size_t l = 0; l < blocks_.size(); ++l)
    add_constraint_gradient(blocks_[l], z, theta_work_, y, static_cast<Index>(l) * c_block, out);
}

const Vec& KktLearningProblem::stationarity_vector(crvec z, int l) {
  update_residuals(z);
  return blocks_[static_cast<std::size_t>(l)].r;
}

double KktLearningProblem::stationarity_residual(crvec z, int l) {
  update_residuals(z);
  return blocks_[static_cast<std::size_t>(l)].r.norm();
}

}  // namespace gpgstack::learning
