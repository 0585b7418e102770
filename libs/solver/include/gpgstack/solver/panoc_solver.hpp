#pragma once
// PANOC: a forward–backward (projected-gradient) method whose steps are blended with
// L-BFGS directions under a line search on the forward–backward envelope (FBE),
// for min ψ(x) over a box. The step size follows a Lipschitz estimate of ∇ψ taken
// by finite differences at the start and raised whenever the quadratic upper bound
// fails, also at line-search candidates (the PANOC⁺ safeguard, so only local
// Lipschitz continuity of ∇ψ is needed).
#include "gpgstack/solver/lbfgs.hpp"
#include "gpgstack/solver/smooth_objective.hpp"
#include "gpgstack/solver/status.hpp"
#include "gpgstack/solver/types.hpp"
#include "gpgstack/solver/work_counters.hpp"

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gpgstack::solver {

/// The stationarity residual ε that PANOC stops on. With p = x̂ − x the
/// projected-gradient step of length γ:
enum class StopCriterion {
  /// ‖−p/γ + ∇ψ(x̂) − ∇ψ(x)‖∞: the norm of an element of the subdifferential of
  /// ψ + ι_C at x̂, i.e. the KKT residual of the point returned. Costs one gradient
  /// per iteration more than the others.
  ApproxKKT,
  /// ‖p‖∞/γ: the fixed-point residual of the forward–backward map, scaled by 1/γ.
  FixedPointResidual,
  /// ‖x − Π_C(x − ∇ψ(x))‖∞: the projected gradient with unit step.
  ProjectedGradient,
};

/// The names of the criteria in scenario files and on command lines.
inline constexpr names::NameTable kStopCriterionNames{
    std::pair{StopCriterion::ApproxKKT, std::string_view("approx_kkt")},
    std::pair{StopCriterion::FixedPointResidual, std::string_view("fixed_point_residual")},
    std::pair{StopCriterion::ProjectedGradient, std::string_view("projected_gradient")}};

constexpr std::string_view to_string(StopCriterion criterion) {
  return kStopCriterionNames.name(criterion);
}
constexpr std::optional<StopCriterion> parse_stop_criterion(std::string_view text) {
  return kStopCriterionNames.parse(text);
}

/// The quasi-Newton direction of the line search.
enum class Direction {
  /// L-BFGS on the forward–backward residual (s = Δx, y = −Δp), flushed when γ changes.
  Lbfgs,
  /// Structured L-BFGS (Pas, Schuurmans, Patrinos 2022): components whose projected
  /// gradient step hits a bound step straight onto it (q_K = p_K); the free ones
  /// take q_J = −H_JJ ∇_Jψ with H built from gradient differences and applied on J
  /// only. Not flushed on γ changes. Pays off when many bounds are active.
  StructuredLbfgs,
  /// Gauss–Newton by conjugate gradients, for objectives that provide curvature
  /// products (SmoothObjective::provides_curvature, e.g. an ALM over a problem with
  /// eval_gauss_newton_prod): with K and J as for StructuredLbfgs, q_K = p_K and
  /// q_J solves (H_JJ + λI) q_J = −∇_Jψ − H_JK p_K approximately by CG
  /// (λ = cg_damping·L). H ⪰ 0, so the direction never suffers from the negative
  /// curvature that makes L-BFGS refuse its pairs on nonconvex least squares.
  GaussNewtonCg,
};

/// The names of the directions in scenario files and on command lines.
inline constexpr names::NameTable kDirectionNames{
    std::pair{Direction::Lbfgs, std::string_view("lbfgs")},
    std::pair{Direction::StructuredLbfgs, std::string_view("structured_lbfgs")},
    std::pair{Direction::GaussNewtonCg, std::string_view("gauss_newton_cg")}};

constexpr std::string_view to_string(Direction direction) {
  return kDirectionNames.name(direction);
}
constexpr std::optional<Direction> parse_direction(std::string_view text) {
  return kDirectionNames.parse(text);
}

/// One PANOC call: its work (WorkCounters: iterations, evaluations, …) and result.
struct PanocStats : WorkCounters {
  SolverStatus status = SolverStatus::Unknown;
  /// Final stationarity residual (of the chosen criterion).
  double epsilon = std::numeric_limits<double>::infinity();
  /// ψ at the returned point.
  double objective = std::numeric_limits<double>::quiet_NaN();
  /// Final step size γ and Lipschitz estimate L (γ·L = step_factor).
  double step_size = 0.0;
  double lipschitz = 0.0;
  Seconds elapsed{0.0};
};

class PanocSolver {
 public:
  struct Options {
    /// Iteration limit.
    int max_iterations = 100;
    /// Wall-clock limit of one call (may be infinite).
    Seconds max_time{300.0};
    /// Evaluation limit of one call: calls to the objective as WorkCounters::
    /// evaluations() counts them (ψ, ψ with ∇ψ, curvature products), the same on
    /// every machine. The call never exceeds it: when the next evaluation would,
    /// it returns the last accepted iterate with status EvaluationLimit (the count
    /// is then exactly max_evaluations). Default: unlimited.
    int max_evaluations = std::numeric_limits<int>::max();
    /// Stop when ε ≤ tolerance (for stand-alone use; the ALM passes its own).
    double tolerance = 1e-8;
    StopCriterion stop_criterion = StopCriterion::ApproxKKT;

    /// Initial Lipschitz constant of ∇ψ; 0 estimates it by a finite difference
    /// along the gradient, h_i = fd_epsilon·∇ψ_i but at least fd_delta in magnitude,
    /// from x to Π_C(x − h) (to x − h if the box leaves no room).
    double initial_lipschitz = 0.0;
    double lipschitz_fd_epsilon = 1e-6;
    double lipschitz_fd_delta = 1e-12;
    /// γ = step_factor / L, in (0, 1).
    double step_factor = 0.95;
    double min_lipschitz = 1e-5;
    double max_lipschitz = 1e20;

    /// β in the FBE sufficient-decrease test φ(x⁺) ≤ φ(x) − β(1−γL)/(2γ)‖p‖², in (0, 1).
    double linesearch_strictness = 0.95;
    /// Below this τ the line search takes the plain FB step (τ = 0).
    double min_linesearch_tau = 1.0 / 256.0;
    /// Give up after this many consecutive iterations that leave x unchanged.
    int max_no_progress = 10;
    /// Rounding slack of the upper-bound and line-search tests: factor·eps·(1+|value|).
    double rounding_tolerance_factor = 10.0;

    Lbfgs::Options lbfgs;
    Direction direction = Direction::Lbfgs;
    /// Plain L-BFGS only: when γ changes, rescale the stored pairs by γ_new/γ_old
    /// instead of flushing them (alpaqa's rescale_on_step_size_changes; off there too).
    bool rescale_lbfgs_on_step_change = false;
    /// GaussNewtonCg: CG iterations per direction, relative residual at which CG
    /// stops, and the damping λ = cg_damping·L added to the curvature model.
    int cg_max_iterations = 20;
    double cg_tolerance = 0.1;
    double cg_damping = 1e-6;
    /// GaussNewtonCg: Levenberg–Marquardt adaptation of the damping within a call.
    /// The Gauss–Newton model drops the Σ rᵢ∇²rᵢ part of the Hessian, which is
    /// large while the residual is; its direction then fails the line search step
    /// after step, and every failure costs a full τ backtrack. So after a failed
    /// line search the damping grows by cg_damping_increase (at most
    /// cg_max_damping·L), after a full step it shrinks by the same factor (down to
    /// cg_damping·L). cg_damping_increase = 1 keeps λ fixed.
    double cg_damping_increase = 10.0;
    double cg_max_damping = 1e2;

    /// Empty when valid, else the name of the offending field and why.
    std::string check() const;
  };

  PanocSolver() = default;
  explicit PanocSolver(const Options& options) : options_(options) {}

  Options& options() { return options_; }
  const Options& options() const { return options_; }

  /// Minimizes ψ over its box from x (projected onto the box first) to the options'
  /// tolerance and time limit. On return x holds the FB point x̂ of the last
  /// iterate, the point the stop criterion speaks of. Throws std::invalid_argument
  /// for invalid options, a size mismatch, a malformed box or a non-finite x.
  PanocStats solve(SmoothObjective& objective, rvec x);
  /// The same with an explicit tolerance, time limit and evaluation limit (the
  /// ALM's inner solves; the limits replace the options' ones).
  PanocStats solve(SmoothObjective& objective, rvec x, double tolerance, Seconds max_time,
                   int max_evaluations);

 private:
  // One PANOC iterate with everything the algorithm knows about it.
  struct Iterate {
    Vec x, grad;            // x, ∇ψ(x)
    Vec p, xhat, grad_hat;  // p = x̂ − x, x̂, ∇ψ(x̂) (ApproxKKT only)
    double psi = 0, psi_hat = 0;
    double grad_dot_p = 0, p_squared = 0;
    double fbe = 0;  // φ_γ(x)
    double gamma = 0, lipschitz = 0;
  };

  void resize(Index n);
  // Projected-gradient step at it.x with it.gamma, doubling it.lipschitz until the
  // quadratic upper bound holds. Returns false if ψ(x̂) stays non-finite.
  bool forward_backward_step(SmoothObjective& objective, Iterate& it, PanocStats& stats);
  // L ≈ ‖∇ψ(x − h) − ∇ψ(x)‖/‖h‖ with h along the gradient (see Options); 1 when
  // no finite difference is possible.
  double estimate_lipschitz(SmoothObjective& objective, const Iterate& at, PanocStats& stats);
  double stationarity(const Box& box, const Iterate& it);
  double margin(double value) const;
  // Whether one more evaluation fits the call's budget; sets exhausted_ if not.
  bool can_evaluate(const PanocStats& stats);
  // free_[i]: the projected-gradient step of component i does not reach a bound
  // (the structured directions act on these). Returns whether any is fixed.
  bool mark_free_components(const Box& box, const Iterate& it);
  // GaussNewtonCg: writes q_ for the iterate; false when CG found no direction.
  bool gauss_newton_direction(SmoothObjective& objective, const Iterate& it, PanocStats& stats);

  Options options_;
  int budget_ = 0;          // evaluation limit of the current call
  bool exhausted_ = false;  // an evaluation was refused: the call ends on EvaluationLimit
  Lbfgs lbfgs_;
  Iterate current_, next_;
  Vec q_, s_, y_, work_;
  Vec cg_r_, cg_d_, cg_p_, cg_hp_;  // GaussNewtonCg workspace
  double cg_damping_factor_ = 0.0;  // GaussNewtonCg: current λ/L (adapted within a call)
  std::vector<bool> free_;          // structured direction: components not on a bound
};

}  // namespace gpgstack::solver
