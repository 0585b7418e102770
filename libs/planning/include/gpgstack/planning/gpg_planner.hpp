#pragma once
// One vehicle's view of the game: the GPG with its own beliefs θ, solved by the
// ALM/PANOC solver from the measured states, warm-started from its previous plan
// shifted by one step. With the exact collision model and its side guide
// (game::SideGuideSettings), each plan first solves from the guide's start with
// the separators' sides held; only if that solve misses the constraint tolerance
// does it solve from the shifted plan. The planner service and the closed-loop simulator both
// plan through this class, so a scenario gives the same plans in one process or
// across several.
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/planning/side_guide.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <array>
#include <memory>
#include <vector>

namespace gpgstack::planning {

struct GpgPlannerOptions {
  solver::AlmSolver::Options solver;
  /// Keep the ALM multipliers y (shifted) between plans. The paper's code starts
  /// every solve from y = 0.
  bool warm_start_multipliers = false;
  /// Keep the penalties Σ and Σ₂ (shifted) between plans. The paper's code starts
  /// every solve from the initial penalties.
  bool warm_start_penalties = false;
};

class GpgPlanner {
 public:
  GpgPlanner(game::GameDefinition definition, std::vector<double> theta, GpgPlannerOptions options);

  void set_parameters(const std::vector<double>& theta) { problem_.set_parameters(theta); }
  const std::vector<double>& parameters() const { return problem_.parameters(); }

  /// Solves the game from the measured states (all vehicles) and returns the
  /// solver's stats; the plan is in solution(). The first call starts from u = 0,
  /// later ones from the previous solution shifted by `elapsed_steps` stages (the
  /// steps since the previous plan: 1 in a closed loop; more when a planner missed
  /// world states). A previous plan `horizon` or more steps old says nothing of the
  /// present: the solve then starts from u = 0 again.
  const solver::AlmStats& plan(const std::vector<Eigen::Vector4d>& states, int elapsed_steps = 1);

  /// How the last plan was found (the exact model with its side guide).
  struct PlanSource {
    bool guided = false;       ///< the plan is the solve from the side guide's start
    bool guide_tried = false;  ///< a guided solve ran (and, if !guided, missed the tolerance)
    /// The guide's solve (work counted in stats().inner too).
    solver::AlmStats guide;
  };
  const PlanSource& plan_source() const { return source_; }

  /// The last plan: inputs of all players over the horizon, multipliers, penalties.
  const solver::AlmIterate& solution() const { return iterate_; }
  /// The stats of the solve whose plan this is; inner counts the work of every
  /// solve of the plan (the guide's and a refused candidate's too), elapsed the
  /// whole call.
  const solver::AlmStats& stats() const { return stats_; }
  /// First input of player p (index into definition().players) in the last plan.
  Eigen::Vector2d first_input(int player) const;
  /// Predicted states x_0 … x_N of a vehicle under the last plan.
  const std::vector<Eigen::Vector4d>& predicted_states(int vehicle);

  /// The solver's options, e.g. to give the next solve a time budget
  /// (max_time) that the planner service derives from its deadline.
  solver::AlmSolver::Options& solver_options() { return solver_.options(); }

  game::GpgProblem& problem() { return problem_; }
  const game::GameDefinition& definition() const { return problem_.definition(); }

 private:
  void shift_warm_start();
  void cold_start();
  // Exact collision model: the separators' reference points move with the
  // measured states, so a shifted separator is re-expressed about its new
  // stage's reference (the same line).
  void keep_separator_references();
  void rebase_separators(int elapsed_steps);
  // What is left of one plan's budget: the solver's max_time and max_evaluations
  // when plan() began, less what each of its solves (the guide's too) used.
  struct PlanBudget {
    solver::Seconds time;
    int evaluations = 0;
    solver::WorkCounters used = {};  // every solve's work, for the plan's stats
    solver::Seconds used_time{0.0};
    bool exhausted() const { return evaluations <= 0 || time <= solver::Seconds(0.0); }
    void spend(const solver::AlmStats& stats);
  };
  // Solves from `iterate` with `share` of what is left, and spends it.
  solver::AlmStats solve_with_share(solver::AlmIterate& iterate, double share, PlanBudget& left);
  // The guide's solve and the guided solve; true when the latter's plan meets the
  // constraint tolerance (it is then in iterate_ and stats_).
  bool solve_guided(const std::vector<Eigen::Vector4d>& states, int elapsed_steps,
                    PlanBudget& left);

  game::GpgProblem problem_;
  GpgPlannerOptions options_;
  solver::AlmSolver solver_;
  solver::AlmIterate iterate_;
  solver::AlmStats stats_;
  bool has_plan_ = false;
  std::vector<std::array<double, 2>> old_references_;  // [k·pairs + q] of the last solve
  std::unique_ptr<SideGuide> guide_;                   // exact model with its guide enabled
  solver::AlmIterate guided_;                          // the guided solve's iterate
  PlanSource source_;
};

}  // namespace gpgstack::planning
