#include "gpgstack/solver/alm_solver.hpp"

#include "option_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace gpgstack::solver {

namespace {
using Clock = std::chrono::steady_clock;

std::string size_error(const char* what, Index got, Index want) {
  return "alm: warm start " + std::string(what) + " has " + std::to_string(got) +
         " components, the problem needs " + std::to_string(want);
}

// Brings an optional warm-start vector to size n: empty means `fill`.
void init_or_check(Vec& v, Index n, double fill, const char* what) {
  if (v.size() == 0 && n > 0) v = Vec::Constant(n, fill);
  if (v.size() != n) throw std::invalid_argument(size_error(what, v.size(), n));
}

double max_or_zero(const Vec& v) { return v.size() ? v.maxCoeff() : 0.0; }
double inf_norm(const Vec& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; }
}  // namespace

std::string PenaltyRule::check(std::string_view name) const {
  using namespace detail;
  return first_error(positive("initial_penalty", initial_penalty, name),
                     require(update_factor >= 1 && std::isfinite(update_factor), "update_factor",
                             update_factor, "finite and >= 1", name),
                     require(increase_threshold >= 0 && increase_threshold <= 1,
                             "increase_threshold", increase_threshold, "in [0, 1]", name),
                     require(max_penalty >= initial_penalty, "max_penalty", max_penalty,
                             ">= initial_penalty", name));
}

void PenaltyRule::update(crvec violation, crvec previous_violation, bool first,
                         rvec penalty) const {
  const double worst = violation.lpNorm<Eigen::Infinity>();
  if (!(worst > 0)) return;
  for (Index j = 0; j < violation.size(); ++j) {
    const double v = std::abs(violation[j]);
    if (v == 0 || !(first || v > increase_threshold * std::abs(previous_violation[j]))) continue;
    const double factor = proportional ? std::max(1.0, update_factor * v / worst) : update_factor;
    penalty[j] = std::min(max_penalty, factor * penalty[j]);
  }
}

std::string AlmSolver::Options::check() const {
  using namespace detail;
  return first_error(
      positive("alm.tolerance", tolerance),
      positive("alm.constraint_tolerance", constraint_tolerance),
      positive("alm.initial_tolerance", initial_tolerance),
      require(tolerance_update_factor > 0 && tolerance_update_factor <= 1,
              "alm.tolerance_update_factor", tolerance_update_factor, "in (0, 1]"),
      positive("alm.max_multiplier", max_multiplier), alm_penalty.check("alm.alm_penalty"),
      quadratic_penalty.check("alm.quadratic_penalty"),
      require(max_iterations >= 1, "alm.max_iterations", max_iterations, ">= 1"),
      require(stall_iterations >= 0 && stall_iterations <= kMaxStallIterations,
              "alm.stall_iterations", stall_iterations, "in [0, 16] (0: off)"),
      in_open_unit("alm.stall_decrease", stall_decrease),
      require(stall_min_violation >= 0 && std::isfinite(stall_min_violation),
              "alm.stall_min_violation", stall_min_violation, "finite and >= 0"),
      require(max_time.count() > 0, "alm.max_time", max_time.count(), "> 0 s"),
      require(max_evaluations >= 1, "alm.max_evaluations", max_evaluations, ">= 1"), inner.check());
}

void AlmSolver::prepare(Problem& problem, AlmIterate& it) {
  if (std::string err = options_.check(); !err.empty()) throw std::invalid_argument(err);
  const ProblemDimensions dims = problem.dimensions();
  if (dims.n < 0 || dims.m < 0 || dims.p < 0)
    throw std::invalid_argument("alm: negative problem dimensions");
  const Box& c = problem.variable_bounds();
  if (c.size() != dims.n)
    throw std::invalid_argument("alm: variable bounds have " + std::to_string(c.size()) +
                                " components, the problem has n = " + std::to_string(dims.n));
  if (std::string err = c.check("variable bounds"); !err.empty())
    throw std::invalid_argument("alm: " + err);
  if (dims.m > 0) {
    const Box& d = problem.constraint_bounds();
    if (d.size() != dims.m)
      throw std::invalid_argument("alm: constraint bounds have " + std::to_string(d.size()) +
                                  " components, the problem has m = " + std::to_string(dims.m));
    if (std::string err = d.check("constraint bounds"); !err.empty())
      throw std::invalid_argument("alm: " + err);
  }
  if (it.x.size() != dims.n) throw std::invalid_argument(size_error("x", it.x.size(), dims.n));
  if (!it.x.allFinite()) throw std::invalid_argument("alm: warm start x is not finite");
  init_or_check(it.y, dims.m, 0.0, "y");
  init_or_check(it.sigma, dims.m, options_.alm_penalty.initial_penalty, "sigma");
  init_or_check(it.sigma_penalty, dims.p, options_.quadratic_penalty.initial_penalty,
                "sigma_penalty");
  if (!it.y.allFinite()) throw std::invalid_argument("alm: warm start y is not finite");
  const auto positive_finite = [](const Vec& v) { return (v.array() > 0).all() && v.allFinite(); };
  if (!positive_finite(it.sigma) || !positive_finite(it.sigma_penalty))
    throw std::invalid_argument("alm: warm start penalties must be finite and > 0");

  if (error_.size() != dims.m) {
    error_.resize(dims.m);
    error_old_.resize(dims.m);
    y_next_.resize(dims.m);
  }
  if (residual_.size() != dims.p) {
    residual_.resize(dims.p);
    residual_old_.resize(dims.p);
  }
  inner_.options() = options_.inner;
  lagrangian_.bind(problem, it.y, it.sigma, it.sigma_penalty);
}

void AlmSolver::project_multipliers(const Box& d, Vec& y) const {
  const double bound = options_.max_multiplier;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (Index j = 0; j < y.size(); ++j) {
    // ŷ = Σ(ζ − Π_D ζ) is ≥ 0 where only the upper side is finite, ≤ 0 where only
    // the lower side is, and 0 where neither is.
    const double lo = d.lower[j] == -inf ? 0.0 : -bound;
    const double hi = d.upper[j] == inf ? 0.0 : bound;
    y[j] = std::clamp(y[j], lo, hi);
  }
}

AlmStats AlmSolver::solve(Problem& problem, AlmIterate& it) {
  const auto start = Clock::now();
  prepare(problem, it);
  const ProblemDimensions dims = problem.dimensions();
  const double tol = options_.tolerance;
  const double delta_tol = options_.constraint_tolerance;
  const bool constrained = dims.m > 0 || dims.p > 0;

  AlmStats stats;
  // Without constraints there is nothing to iterate on: one solve at the final tolerance.
  double inner_tol = constrained ? std::max(options_.initial_tolerance, tol) : tol;
  bool first_alm_update = true, first_penalty_update = true;
  for (int i = 0;; ++i) {
    if (dims.m > 0) project_multipliers(problem.constraint_bounds(), it.y);
    const Seconds remaining = options_.max_time - (Clock::now() - start);
    const int evaluations_left = options_.max_evaluations - stats.inner.evaluations();
    const PanocStats inner =
        inner_.solve(lagrangian_, it.x, inner_tol, std::min(options_.inner.max_time, remaining),
                     std::min(options_.inner.max_evaluations, evaluations_left));
    stats.outer_iterations = i + 1;
    stats.inner += inner;
    stats.last_inner_status = inner.status;
    stats.epsilon = inner.epsilon;
    if (is_limit(inner.status)) ++stats.inner_limit_hits;

    stats.objective = lagrangian_.constraint_state(it.x, error_, residual_, y_next_);
    if (dims.m > 0) it.y = y_next_;
    stats.delta = inf_norm(error_);
    stats.delta_penalty = inf_norm(residual_);
    if (inner.status == SolverStatus::NotFinite || !std::isfinite(stats.objective) ||
        !std::isfinite(stats.delta) || !std::isfinite(stats.delta_penalty)) {
      stats.status = SolverStatus::NotFinite;
      break;
    }
    const bool feasible = stats.delta <= delta_tol && stats.delta_penalty <= delta_tol;
    if (inner.status == SolverStatus::Converged && inner.epsilon <= tol && feasible) {
      stats.status = SolverStatus::Converged;
      break;
    }
    if (!constrained) {
      stats.status = inner.status;
      break;
    }
    if (Clock::now() - start >= options_.max_time) {
      stats.status = SolverStatus::TimeLimit;
      break;
    }
    if (stats.inner.evaluations() >= options_.max_evaluations) {
      stats.status = SolverStatus::EvaluationLimit;
      break;
    }
    if (i + 1 >= options_.max_iterations) {
      stats.status = SolverStatus::MaxIterations;
      break;
    }

    if (stats.delta > delta_tol) {
      options_.alm_penalty.update(error_, error_old_, first_alm_update, it.sigma);
      error_old_ = error_;
      first_alm_update = false;
    }
    if (stats.delta_penalty > delta_tol) {
      options_.quadratic_penalty.update(residual_, residual_old_, first_penalty_update,
                                        it.sigma_penalty);
      residual_old_ = residual_;
      first_penalty_update = false;
    }
    // Infeasibility: every component still violated has its penalty at the cap, so
    // further outer iterations cannot change the picture.
    bool any_violated = false, all_capped = true;
    for (Index j = 0; j < dims.m; ++j)
      if (std::abs(error_[j]) > delta_tol) {
        any_violated = true;
        all_capped &= it.sigma[j] >= options_.alm_penalty.max_penalty;
      }
    for (Index j = 0; j < dims.p; ++j)
      if (std::abs(residual_[j]) > delta_tol) {
        any_violated = true;
        all_capped &= it.sigma_penalty[j] >= options_.quadratic_penalty.max_penalty;
      }
    if (any_violated && all_capped) {
      stats.status = SolverStatus::Infeasible;
      break;
    }
    // Stalled: the violation of the last stall_iterations outer iterations, with
    // penalties raised after each, did not fall by the factor stall_decrease.
    const int window = options_.stall_iterations;
    if (window > 0) {
      const double violation = std::max(stats.delta, stats.delta_penalty);
      std::copy(violations_.begin() + 1, violations_.begin() + window + 1, violations_.begin());
      violations_[static_cast<std::size_t>(window)] = violation;
      if (i >= window && violation > options_.stall_min_violation &&
          violation > options_.stall_decrease * violations_[0]) {
        stats.status = SolverStatus::Infeasible;
        stats.stalled = true;
        break;
      }
    }
    inner_tol = std::max(options_.tolerance_update_factor * inner_tol, tol);
  }

  stats.max_sigma = max_or_zero(it.sigma);
  stats.max_sigma_penalty = max_or_zero(it.sigma_penalty);
  stats.max_abs_multiplier = inf_norm(it.y);
  stats.elapsed = Clock::now() - start;
  return stats;
}

void reset_duals(AlmIterate& iterate, const ProblemDimensions& dims,
                 const AlmSolver::Options& options) {
  iterate.y.setZero(dims.m);
  iterate.sigma.setConstant(dims.m, options.alm_penalty.initial_penalty);
  iterate.sigma_penalty.setConstant(dims.p, options.quadratic_penalty.initial_penalty);
}

AlmSolver::Options with_limit_mode(AlmSolver::Options options, LimitMode mode) {
  if (mode == LimitMode::Deterministic) {
    options.max_time = Seconds(std::numeric_limits<double>::infinity());
    options.inner.max_time = Seconds(std::numeric_limits<double>::infinity());
  }
  return options;
}

}  // namespace gpgstack::solver
