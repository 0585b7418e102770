#include "gpgstack/solver/panoc_solver.hpp"

#include "option_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace gpgstack::solver {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double eps = std::numeric_limits<double>::epsilon();

bool all_finite(crvec v) { return v.allFinite(); }
}  // namespace

std::string PanocSolver::Options::check() const {
  using namespace detail;
  return first_error(
      require(max_iterations >= 0, "panoc.max_iterations", max_iterations, ">= 0"),
      require(max_time.count() > 0, "panoc.max_time", max_time.count(), "> 0 s"),
      require(max_evaluations >= 1, "panoc.max_evaluations", max_evaluations, ">= 1"),
      require(tolerance > 0, "panoc.tolerance", tolerance, "> 0"),
      require(initial_lipschitz >= 0 && std::isfinite(initial_lipschitz), "panoc.initial_lipschitz",
              initial_lipschitz, "finite and >= 0 (0: estimate)"),
      positive("panoc.lipschitz_fd_epsilon", lipschitz_fd_epsilon),
      positive("panoc.lipschitz_fd_delta", lipschitz_fd_delta),
      in_open_unit("panoc.step_factor", step_factor),
      positive("panoc.min_lipschitz", min_lipschitz),
      require(max_lipschitz >= min_lipschitz, "panoc.max_lipschitz", max_lipschitz,
              ">= min_lipschitz"),
      in_open_unit("panoc.linesearch_strictness", linesearch_strictness),
      in_open_unit("panoc.min_linesearch_tau", min_linesearch_tau),
      require(max_no_progress >= 1, "panoc.max_no_progress", max_no_progress, ">= 1"),
      require(rounding_tolerance_factor >= 0, "panoc.rounding_tolerance_factor",
              rounding_tolerance_factor, ">= 0"),
      require(cg_max_iterations >= 1, "panoc.cg_max_iterations", cg_max_iterations, ">= 1"),
      in_open_unit("panoc.cg_tolerance", cg_tolerance),
      require(cg_damping >= 0 && std::isfinite(cg_damping), "panoc.cg_damping", cg_damping,
              "finite and >= 0"),
      require(cg_damping_increase >= 1 && std::isfinite(cg_damping_increase),
              "panoc.cg_damping_increase", cg_damping_increase, "finite and >= 1"),
      require(cg_max_damping >= cg_damping && std::isfinite(cg_max_damping), "panoc.cg_max_damping",
              cg_max_damping, "finite and >= cg_damping"),
      lbfgs.check());
}

void PanocSolver::resize(Index n) {
  for (Iterate* it : {&current_, &next_}) {
    if (it->x.size() == n) continue;
    it->x.resize(n);
    it->grad.resize(n);
    it->p.resize(n);
    it->xhat.resize(n);
    it->grad_hat.resize(n);
  }
  if (q_.size() != n) {
    q_.resize(n);
    s_.resize(n);
    y_.resize(n);
    work_.resize(n);
    cg_r_.resize(n);
    cg_d_.resize(n);
    cg_p_.resize(n);
    cg_hp_.resize(n);
    free_.assign(static_cast<std::size_t>(n), true);
  }
  lbfgs_.configure(n, options_.lbfgs);
}

bool PanocSolver::can_evaluate(const PanocStats& stats) {
  if (stats.evaluations() < budget_) return true;
  exhausted_ = true;
  return false;
}

double PanocSolver::margin(double value) const {
  return (1.0 + std::abs(value)) * options_.rounding_tolerance_factor * eps;
}

bool PanocSolver::forward_backward_step(SmoothObjective& objective, Iterate& it,
                                        PanocStats& stats) {
  const Box& box = objective.bounds();
  const bool need_grad_hat = options_.stop_criterion == StopCriterion::ApproxKKT;
  for (;;) {
    // p is computed directly as the clamped step (not as x̂ − x) so that components
    // on a bound give exactly zero.
    it.p = (-it.gamma * it.grad).cwiseMax(box.lower - it.x).cwiseMin(box.upper - it.x);
    it.xhat = it.x + it.p;
    it.grad_dot_p = it.grad.dot(it.p);
    it.p_squared = it.p.squaredNorm();
    if (!can_evaluate(stats)) return false;
    if (need_grad_hat) {
      it.psi_hat = objective.value_and_gradient(it.xhat, it.grad_hat);
      ++stats.gradient_evaluations;
    } else {
      it.psi_hat = objective.value(it.xhat);
      ++stats.objective_evaluations;
    }
    const bool finite = std::isfinite(it.psi_hat) && (!need_grad_hat || all_finite(it.grad_hat));
    // Quadratic upper bound (descent lemma) with the current L.
    const double bound =
        it.psi + it.grad_dot_p + 0.5 * it.lipschitz * it.p_squared + margin(it.psi);
    if (finite && it.psi_hat <= bound) break;
    if (it.lipschitz >= options_.max_lipschitz) {
      if (!finite) return false;
      break;  // cannot shrink the step further; accept it as is
    }
    it.lipschitz *= 2;
    it.gamma /= 2;
    ++stats.step_size_backtracks;
  }
  it.fbe = it.psi + it.grad_dot_p + it.p_squared / (2 * it.gamma);
  return true;
}

double PanocSolver::estimate_lipschitz(SmoothObjective& objective, const Iterate& at,
                                       PanocStats& stats) {
  const Box& box = objective.bounds();
  // Step h = fd_epsilon·∇ψ, each component at least fd_delta in magnitude.
  for (Index i = 0; i < at.x.size(); ++i) {
    const double g = at.grad[i];
    const double h = options_.lipschitz_fd_epsilon * g;
    s_[i] = std::abs(h) >= options_.lipschitz_fd_delta
                ? h
                : std::copysign(options_.lipschitz_fd_delta, g);
  }
  // Try the point inside the box first (ψ may be undefined outside it), then the
  // plain x − h when the box leaves no room to move.
  for (const bool inside_box : {true, false}) {
    Iterate& probe = next_;
    probe.x = at.x - s_;
    if (inside_box) probe.x = probe.x.cwiseMax(box.lower).cwiseMin(box.upper);
    const double step = (probe.x - at.x).norm();
    if (!(step > 0)) continue;
    if (!can_evaluate(stats)) return 1.0;
    objective.value_and_gradient(probe.x, probe.grad);
    ++stats.gradient_evaluations;
    const double estimate = (probe.grad - at.grad).norm() / step;
    if (std::isfinite(estimate)) return estimate;
  }
  // No usable difference: start from L = 1; the upper-bound test raises it as needed.
  return 1.0;
}

bool PanocSolver::mark_free_components(const Box& box, const Iterate& it) {
  bool any_fixed = false;
  for (Index i = 0; i < it.x.size(); ++i) {
    const double step = it.x[i] - it.gamma * it.grad[i];
    const bool free = box.lower[i] < step && step < box.upper[i];
    free_[static_cast<std::size_t>(i)] = free;
    any_fixed = any_fixed || !free;
  }
  return any_fixed;
}

bool PanocSolver::gauss_newton_direction(SmoothObjective& objective, const Iterate& it,
                                         PanocStats& stats) {
  const Box& box = objective.bounds();
  const Index n = it.x.size();
  objective.prepare_curvature(it.x);
  const bool any_fixed = mark_free_components(box, it);
  auto mask_to_free = [&](rvec v) {
    for (Index i = 0; i < n; ++i)
      if (!free_[static_cast<std::size_t>(i)]) v[i] = 0;
  };
  // Right-hand side −∇_Jψ − H_JK p_K: the fixed components move by p_K.
  cg_r_ = -it.grad;
  if (any_fixed) {
    for (Index i = 0; i < n; ++i) work_[i] = free_[static_cast<std::size_t>(i)] ? 0.0 : it.p[i];
    if (work_.squaredNorm() > 0) {
      if (!can_evaluate(stats)) return false;
      objective.curvature_product(work_, cg_hp_);
      ++stats.curvature_products;
      cg_r_ -= cg_hp_;
    }
  }
  mask_to_free(cg_r_);
  const double damping = cg_damping_factor_ * it.lipschitz;
  cg_d_.setZero();
  cg_p_ = cg_r_;
  double rr = cg_r_.squaredNorm();
  const double stop = options_.cg_tolerance * options_.cg_tolerance * rr;
  for (int j = 0; j < options_.cg_max_iterations && rr > stop; ++j) {
    if (!can_evaluate(stats)) return false;
    objective.curvature_product(cg_p_, cg_hp_);
    ++stats.curvature_products;
    mask_to_free(cg_hp_);
    cg_hp_ += damping * cg_p_;
    const double curvature = cg_p_.dot(cg_hp_);
    if (!(curvature > 0) || !std::isfinite(curvature)) {
      if (j == 0) return false;
      break;  // keep what CG has: a descent direction of the model
    }
    const double alpha = rr / curvature;
    cg_d_ += alpha * cg_p_;
    cg_r_ -= alpha * cg_hp_;
    const double rr_next = cg_r_.squaredNorm();
    cg_p_ = cg_r_ + (rr_next / rr) * cg_p_;
    rr = rr_next;
  }
  for (Index i = 0; i < n; ++i) q_[i] = free_[static_cast<std::size_t>(i)] ? cg_d_[i] : it.p[i];
  return true;
}

double PanocSolver::stationarity(const Box& box, const Iterate& it) {
  switch (options_.stop_criterion) {
    case StopCriterion::ApproxKKT:
      // γ⁻¹(x − x̂) + ∇ψ(x̂) − ∇ψ(x), grouped to avoid cancellation.
      work_ = (it.grad_hat - it.grad) - it.p / it.gamma;
      return work_.lpNorm<Eigen::Infinity>();
    case StopCriterion::FixedPointResidual: return it.p.lpNorm<Eigen::Infinity>() / it.gamma;
    case StopCriterion::ProjectedGradient:
      work_ = it.x - (it.x - it.grad).cwiseMax(box.lower).cwiseMin(box.upper);
      return work_.lpNorm<Eigen::Infinity>();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

PanocStats PanocSolver::solve(SmoothObjective& objective, rvec x) {
  return solve(objective, x, options_.tolerance, options_.max_time, options_.max_evaluations);
}

PanocStats PanocSolver::solve(SmoothObjective& objective, rvec x_io, double tolerance,
                              Seconds max_time, int max_evaluations) {
  const auto start = Clock::now();
  if (std::string err = options_.check(); !err.empty()) throw std::invalid_argument(err);
  if (!(tolerance > 0))
    throw std::invalid_argument("panoc: tolerance " + std::to_string(tolerance) +
                                " is out of range: must be > 0");
  if (max_evaluations < 1)
    throw std::invalid_argument("panoc: max_evaluations " + std::to_string(max_evaluations) +
                                " is out of range: must be >= 1");
  const Index n = objective.size();
  const Box& box = objective.bounds();
  if (x_io.size() != n || box.size() != n)
    throw std::invalid_argument("panoc: x has " + std::to_string(x_io.size()) +
                                " components, the problem " + std::to_string(n) + " and its box " +
                                std::to_string(box.size()));
  if (std::string err = box.check("variable bounds"); !err.empty())
    throw std::invalid_argument("panoc: " + err);
  if (!all_finite(x_io)) throw std::invalid_argument("panoc: initial x is not finite");
  if (options_.direction == Direction::GaussNewtonCg && !objective.provides_curvature())
    throw std::invalid_argument(
        "panoc: direction gauss_newton_cg needs an objective with curvature products "
        "(a problem that implements eval_gauss_newton_prod)");

  resize(n);
  budget_ = max_evaluations;
  exhausted_ = false;
  cg_damping_factor_ = options_.cg_damping;
  PanocStats stats;
  Iterate* cur = &current_;
  Iterate* nxt = &next_;
  auto finish = [&](SolverStatus status) {
    stats.status = status;
    x_io = cur->xhat;
    stats.objective = cur->psi_hat;
    stats.step_size = cur->gamma;
    stats.lipschitz = cur->lipschitz;
    stats.elapsed = Clock::now() - start;
    return stats;
  };

  cur->x = x_io.cwiseMax(box.lower).cwiseMin(box.upper);
  cur->xhat = cur->x;
  cur->psi = objective.value_and_gradient(cur->x, cur->grad);
  cur->psi_hat = cur->psi;
  ++stats.gradient_evaluations;
  if (!std::isfinite(cur->psi) || !all_finite(cur->grad)) return finish(SolverStatus::NotFinite);
  // Out of evaluations before the first FB step: return the (projected) start.
  auto start_exhausted = [&] {
    cur->xhat = cur->x;
    cur->psi_hat = cur->psi;
    return finish(SolverStatus::EvaluationLimit);
  };

  double lipschitz = options_.initial_lipschitz;
  if (lipschitz <= 0) lipschitz = estimate_lipschitz(objective, *cur, stats);
  if (exhausted_) return start_exhausted();
  cur->lipschitz = std::clamp(lipschitz, options_.min_lipschitz, options_.max_lipschitz);
  cur->gamma = options_.step_factor / cur->lipschitz;
  if (!forward_backward_step(objective, *cur, stats))
    return exhausted_ ? start_exhausted() : finish(SolverStatus::NotFinite);

  const bool grad_hat_known = options_.stop_criterion == StopCriterion::ApproxKKT;
  int no_progress = 0;
  for (int k = 0;; ++k) {
    stats.iterations = k;
    stats.epsilon = stationarity(box, *cur);
    if (!std::isfinite(stats.epsilon)) return finish(SolverStatus::NotFinite);
    if (stats.epsilon <= tolerance) return finish(SolverStatus::Converged);
    if (k >= options_.max_iterations) return finish(SolverStatus::MaxIterations);
    if (Clock::now() - start >= max_time) return finish(SolverStatus::TimeLimit);
    if (stats.evaluations() >= budget_) return finish(SolverStatus::EvaluationLimit);
    if (no_progress >= options_.max_no_progress) return finish(SolverStatus::NoProgress);

    // Quasi-Newton direction; none at the first iteration.
    bool have_direction = false;
    if (options_.direction == Direction::GaussNewtonCg) {
      have_direction = gauss_newton_direction(objective, *cur, stats);
      if (exhausted_) return finish(SolverStatus::EvaluationLimit);
    } else if (k > 0 && options_.direction == Direction::Lbfgs) {
      have_direction = lbfgs_.apply(cur->p, q_);
    } else if (k > 0) {
      mark_free_components(box, *cur);
      work_ = -cur->grad;
      have_direction = lbfgs_.apply_masked(work_, free_, q_);
      if (have_direction)
        for (Index i = 0; i < n; ++i)
          if (!free_[static_cast<std::size_t>(i)]) q_[i] = cur->p[i];
    }
    have_direction = have_direction && all_finite(q_);
    double tau = have_direction ? 1.0 : 0.0;
    nxt->gamma = cur->gamma;
    nxt->lipschitz = cur->lipschitz;
    const double sigma =
        options_.linesearch_strictness * (1 - cur->gamma * cur->lipschitz) / (2 * cur->gamma);
    const double target = cur->fbe - sigma * cur->p_squared;

    for (;;) {
      if (tau == 0) {
        // The plain FB step x⁺ = x̂: its decrease is guaranteed by the upper bound.
        nxt->x = cur->xhat;
        if (grad_hat_known) {
          nxt->psi = cur->psi_hat;
          nxt->grad = cur->grad_hat;
        } else {
          if (!can_evaluate(stats)) return finish(SolverStatus::EvaluationLimit);
          nxt->psi = objective.value_and_gradient(nxt->x, nxt->grad);
          ++stats.gradient_evaluations;
        }
      } else {
        if (!can_evaluate(stats)) return finish(SolverStatus::EvaluationLimit);
        nxt->x = cur->x + (1 - tau) * cur->p + tau * q_;
        nxt->psi = objective.value_and_gradient(nxt->x, nxt->grad);
        ++stats.gradient_evaluations;
        if (!std::isfinite(nxt->psi) || !all_finite(nxt->grad)) {
          // The direction leads where ψ is undefined: drop it.
          tau = 0;
          ++stats.linesearch_failures;
          lbfgs_.reset();
          continue;
        }
      }
      if (!std::isfinite(nxt->psi) || !all_finite(nxt->grad))
        return finish(SolverStatus::NotFinite);
      if (!forward_backward_step(objective, *nxt, stats)) {
        if (exhausted_) return finish(SolverStatus::EvaluationLimit);
        if (tau == 0) return finish(SolverStatus::NotFinite);
        tau = 0;
        ++stats.linesearch_failures;
        continue;
      }
      if (tau == 0 || nxt->fbe <= target + margin(cur->fbe)) break;
      tau /= 2;
      if (tau < options_.min_linesearch_tau) {
        tau = 0;
        ++stats.linesearch_failures;
      }
    }
    if (options_.direction == Direction::GaussNewtonCg && have_direction) {
      // Levenberg–Marquardt: trust the model less after it failed, more after a full step.
      if (tau == 0)
        cg_damping_factor_ =
            std::min(options_.cg_max_damping, cg_damping_factor_ * options_.cg_damping_increase);
      else if (tau == 1)
        cg_damping_factor_ =
            std::max(options_.cg_damping, cg_damping_factor_ / options_.cg_damping_increase);
    }

    // L-BFGS pair. Structured: s = Δx, y = Δ∇ψ, independent of γ. Plain: s = Δx,
    // y = −Δp; residuals at different γ are not comparable, so a step-size change
    // flushes the memory instead.
    if (options_.direction == Direction::GaussNewtonCg) {
      // No memory: the direction is rebuilt from the curvature model each time.
    } else if (options_.direction == Direction::StructuredLbfgs) {
      s_ = nxt->x - cur->x;
      y_ = nxt->grad - cur->grad;
      if (!lbfgs_.force_update(s_, y_)) ++stats.lbfgs_rejected;
    } else if (nxt->gamma != cur->gamma && !options_.rescale_lbfgs_on_step_change) {
      lbfgs_.reset();
    } else {
      if (nxt->gamma != cur->gamma) {
        // p ∝ γ: express the stored pairs and p_k at the new step size.
        lbfgs_.scale_y(nxt->gamma / cur->gamma);
        cur->p *= nxt->gamma / cur->gamma;
      }
      s_ = nxt->x - cur->x;
      y_ = cur->p - nxt->p;
      if (!lbfgs_.update(s_, y_, std::sqrt(nxt->p_squared) / nxt->gamma)) ++stats.lbfgs_rejected;
    }
    no_progress = nxt->x == cur->x ? no_progress + 1 : 0;
    std::swap(cur, nxt);
  }
}

}  // namespace gpgstack::solver
