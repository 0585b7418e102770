#pragma once
// Augmented Lagrangian method around PANOC, for the Problem of problem.hpp:
// multipliers and per-component penalties for g(x) ∈ D, and a second group h(x) = 0
// handled by a pure quadratic penalty with its own per-component weights Σ₂.
#include "gpgstack/solver/augmented_lagrangian.hpp"
#include "gpgstack/solver/panoc_solver.hpp"
#include "gpgstack/solver/problem.hpp"
#include "gpgstack/solver/status.hpp"
#include "gpgstack/solver/work_counters.hpp"

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace gpgstack::solver {

/// Per-component penalty update after an outer iteration with violations v. A
/// component is raised if it is the first update or its violation did not shrink
/// enough, |v_j| > increase_threshold·|v_j,old|; then
///   proportional (default): Σ_j ← min(max_penalty, max(1, Δ·|v_j|/‖v‖∞)·Σ_j),
///     so the worst component grows by Δ and the others in proportion (alpaqa, QPALM);
///   otherwise:              Σ_j ← min(max_penalty, Δ·Σ_j) for every violated one.
/// Penalties never decrease. The ALM skips the update once ‖v‖∞ ≤ δ.
struct PenaltyRule {
  double initial_penalty = 1.0;
  double update_factor = 10.0;      ///< Δ
  double increase_threshold = 0.1;  ///< θ
  double max_penalty = 1e9;
  bool proportional = true;

  /// Empty when valid, else "<name>.<field> = value is out of range: …".
  std::string check(std::string_view name) const;
  void update(crvec violation, crvec previous_violation, bool first, rvec penalty) const;
};

/// Warm start in, solution out. Empty y or penalties mean "start from the
/// defaults" (y = 0, Σ = initial_penalty); after a call all have their full size,
/// so an MPC loop shifts x and passes the same object again.
struct AlmIterate {
  Vec x{};              ///< decision variables (n)
  Vec y{};              ///< ALM multipliers (m)
  Vec sigma{};          ///< ALM penalties Σ (m)
  Vec sigma_penalty{};  ///< quadratic-penalty weights Σ₂ (p)
};

struct AlmStats {
  SolverStatus status = SolverStatus::Unknown;
  int outer_iterations = 0;
  /// The inner solves' work, summed (inner.iterations, inner.evaluations(), …).
  WorkCounters inner;
  /// Stationarity residual ε of the last inner solve.
  double epsilon = std::numeric_limits<double>::infinity();
  /// ‖g(x) − Π_D(g(x) + Σ⁻¹y)‖∞ of the ALM group at the returned x.
  double delta = std::numeric_limits<double>::infinity();
  /// ‖h(x)‖∞ of the quadratic-penalty group at the returned x.
  double delta_penalty = std::numeric_limits<double>::infinity();
  /// f at the returned x.
  double objective = std::numeric_limits<double>::quiet_NaN();
  /// Summary of the final Σ, Σ₂ and y (the vectors themselves are in AlmIterate).
  double max_sigma = 0.0;
  double max_sigma_penalty = 0.0;
  double max_abs_multiplier = 0.0;
  SolverStatus last_inner_status = SolverStatus::Unknown;
  /// Inner solves that stopped on a limit (iterations, time or evaluations).
  int inner_limit_hits = 0;
  /// Infeasible because the violation stalled (Options::stall_iterations), not
  /// because every violated penalty reached its cap.
  bool stalled = false;
  Seconds elapsed{0.0};
};

class AlmSolver {
 public:
  struct Options {
    /// ε: required stationarity of the final inner solve.
    double tolerance = 1e-5;
    /// δ: required feasibility, for both ‖e‖∞ (ALM group) and ‖h‖∞ (penalty group).
    double constraint_tolerance = 1e-5;
    /// ε₀: tolerance of the first inner solve; then ε_{i+1} = max(ρ·ε_i, ε).
    double initial_tolerance = 1.0;
    double tolerance_update_factor = 0.1;  ///< ρ
    /// Multipliers are clamped to [−M, M] before every inner solve (and to the
    /// sign the constraint's finite side allows).
    double max_multiplier = 1e9;
    PenaltyRule alm_penalty;        ///< Σ of g(x) ∈ D
    PenaltyRule quadratic_penalty;  ///< Σ₂ of h(x) = 0
    int max_iterations = 100;       ///< outer iterations
    /// Stalled violation: the call ends with Infeasible once the worst violation
    /// max(δ, δ₂) has not fallen below stall_decrease times its value
    /// stall_iterations outer iterations earlier, the penalties having been raised
    /// in between. A problem with no feasible point near (a collision that can no
    /// longer be avoided) otherwise raises its penalties to their cap, one outer
    /// iteration after another, each inner solve harder than the last; the planner
    /// needs the verdict early to fall back. 0 (the default): off, only the
    /// penalty cap declares infeasibility. At most kMaxStallIterations.
    int stall_iterations = 0;
    double stall_decrease = 0.5;
    /// A violation at or below this is never called stalled: close to the
    /// tolerance δ it is slow convergence, not a missing feasible point.
    double stall_min_violation = 0.0;
    static constexpr int kMaxStallIterations = 16;
    Seconds max_time{300.0};  ///< for the whole call, inner solves included (may be infinite)
    /// Evaluations of ψ for the whole call, summed over the inner solves as
    /// WorkCounters::evaluations() counts them; the call never exceeds it and stops
    /// with EvaluationLimit when it is used up. Default: unlimited. (The ALM's own
    /// evaluation of f and the constraints after each inner solve is not counted.)
    int max_evaluations = std::numeric_limits<int>::max();
    /// The inner solver; its max_time and max_evaluations also cap each inner
    /// solve, its tolerance is replaced by the ALM schedule.
    PanocSolver::Options inner;

    std::string check() const;
  };

  AlmSolver() = default;
  explicit AlmSolver(const Options& options) : options_(options), inner_(options.inner) {}

  Options& options() { return options_; }
  const Options& options() const { return options_; }

  /// Solves from the warm start in `iterate` and writes the solution back to it.
  /// Throws std::invalid_argument for invalid options, a malformed problem (sizes,
  /// boxes) or a bad warm start (wrong sizes, non-finite x or y, Σ not positive).
  AlmStats solve(Problem& problem, AlmIterate& iterate);

 private:
  void prepare(Problem& problem, AlmIterate& iterate);
  void project_multipliers(const Box& d, Vec& y) const;

  Options options_;
  PanocSolver inner_;
  AugmentedLagrangian lagrangian_;
  Vec error_, error_old_, residual_, residual_old_, y_next_;
  std::array<double, Options::kMaxStallIterations + 1> violations_{};  // newest last, per outer
};

/// The duals of a solve started afresh: y = 0 and Σ, Σ₂ at the options' initial
/// penalties, sized for `dims` (no allocation once they have that size).
void reset_duals(AlmIterate& iterate, const ProblemDimensions& dims,
                 const AlmSolver::Options& options);

/// Which limits end a solve that has not converged. Both keep the iteration and
/// evaluation limits of the options; they differ in the wall-clock caps.
enum class LimitMode {
  /// No wall-clock caps (max_time infinite, outer and inner): only iterations and
  /// evaluations limit a call, so the result does not depend on the speed or load
  /// of the machine: every run of the same build gives the same bits.
  /// For experiments, tests and comparisons across processes.
  Deterministic,
  /// The options' time caps apply as set (the real-time setting of a planner).
  Realtime,
};

inline constexpr names::NameTable kLimitModeNames{
    std::pair{LimitMode::Deterministic, std::string_view("deterministic")},
    std::pair{LimitMode::Realtime, std::string_view("realtime")}};

constexpr std::string_view to_string(LimitMode mode) { return kLimitModeNames.name(mode); }
constexpr std::optional<LimitMode> parse_limit_mode(std::string_view text) {
  return kLimitModeNames.parse(text);
}

/// The options as `mode` runs them: Deterministic sets max_time and inner.max_time
/// to infinity, Realtime returns them unchanged.
AlmSolver::Options with_limit_mode(AlmSolver::Options options, LimitMode mode);

}  // namespace gpgstack::solver
