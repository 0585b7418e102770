#pragma once
// The online learner of an autonomous car: keeps the last L observations and,
// once it has L, re-estimates the human parameters after every step by solving
// the KKT learning problem with the ALM/PANOC solver, warm-started from the car's
// own GPG solution (the paper's Remark in section IV).
#include "gpgstack/learning/kkt_learning_problem.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <deque>
#include <limits>
#include <string>
#include <vector>

namespace gpgstack::learning {

struct OnlineLearnerOptions {
  /// What is learned, from how many observations, with which regularization.
  KktLearningProblem::Options problem;
  /// Warm start μ = max(0, −y) from the GPG's multipliers (the sign that makes them
  /// KKT multipliers of h ≥ 0); false: max(0, y), which is what the authors' code did.
  bool negate_multipliers = true;
  /// Start the bound multipliers μb at the values that explain the inputs on their
  /// bounds (KktLearningProblem::fit_bound_multipliers) instead of 0 (the authors').
  bool fit_bound_multipliers = false;
  /// Apply an update whose solve stopped short of convergence (on a limit, or
  /// infeasible), as the authors' code does (true). false: the belief stays what
  /// it was (Update::kept): an estimate the solver could not settle can make the
  /// car's next games ones it cannot solve in time; measured on the exact-model
  /// scenes, two learning runs collided with the first and none with the second.
  bool apply_unconverged = true;
  /// Multipliers of constraints inactive by more than this at the warm start are
  /// pinned to zero for the update (KktLearningProblem::pin_inactive_multipliers):
  /// road constraints with h > threshold [m], input bounds with
  /// (ub − u)(u − lb) > threshold. Infinite (the default, the paper's): none.
  /// Measured on the merging scene (0.1 with the Gauss–Newton direction): the
  /// updates that ran into the evaluation cap converge in a tenth of it.
  double inactive_threshold = std::numeric_limits<double>::infinity();
  solver::AlmSolver::Options solver;
};

class OnlineLearner {
 public:
  OnlineLearner(std::shared_ptr<const game::GameDefinition> def,
                std::shared_ptr<const game::GameLayout> layout, OnlineLearnerOptions options);

  struct Update {
    bool updated = false;       ///< false until L observations are in
    std::vector<double> theta;  ///< the new θ̂ (θ_now when not updated)
    solver::AlmStats stats;
    double residual = 0.0;  ///< ‖∇_u L‖ of the newest observation at the result
    /// The solve did not converge and options.apply_unconverged is false: theta
    /// is θ_now.
    bool kept = false;
  };

  /// Adds an observation and, with L of them, solves for θ̂ starting from θ_now.
  Update observe(Observation observation, const std::vector<double>& theta_now);

  /// Why `update` may not replace the belief (θ̂ not finite or of another size
  /// than `parameters`, its residual not finite, or kept: the solve did not
  /// converge), or empty when it may. The one rule of every user of a learner.
  static std::string rejection(const Update& update, std::size_t parameters);

 private:
  OnlineLearnerOptions options_;
  KktLearningProblem problem_;
  solver::AlmSolver solver_;
  std::deque<Observation> history_;  // newest first
  solver::AlmIterate iterate_;
};

}  // namespace gpgstack::learning
