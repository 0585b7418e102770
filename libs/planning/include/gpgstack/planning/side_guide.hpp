#pragma once
// The side guide of the exact collision model (game::SideGuideSettings says why):
// before each exact solve it solves the same game in the paper's product form on
// a longer horizon and turns its solution into the exact solve's start, the first
// stages of every player's inputs and, per pair and stage, the separator at the
// best separating axis of the guide's poses. The planner then holds each
// separator's angle near that axis (GpgProblem::hold_separator_sides), so the
// exact solve keeps the guide's choice of who passes whom and adds the margin.
//
//   SideGuide guide(exact.definition(), theta, solver_options);
//   guide.seed(states, 1, exact.parameters(), exact, start);   // start.x set
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <memory>
#include <vector>

namespace gpgstack::planning {

class GpgPlanner;

class SideGuide {
 public:
  /// The guide of the exact game `exact` (separating-hyperplane model): its
  /// product-form game on exact.collision.guide.horizon stages (0: twice the
  /// game's). Throws std::invalid_argument for another model or a guide horizon
  /// below the game's.
  SideGuide(const game::GameDefinition& exact, const std::vector<double>& theta,
            const solver::AlmSolver::Options& exact_solver);
  ~SideGuide();
  SideGuide(const SideGuide&) = delete;
  SideGuide& operator=(const SideGuide&) = delete;

  /// The product-form game the guide solves: the exact game's vehicles, costs,
  /// pairs and road on the guide's horizon, with the paper's ε = 1e-4 and nose
  /// weight 10.
  static game::GameDefinition guide_definition(const game::GameDefinition& exact);
  /// The guide's solver: the exact game's, with the paper's settings for the
  /// product form where they differ (quadratic penalty from 0.1, whose
  /// constraints are products of four distances, not metres; Gauss–Newton CG
  /// directions, which the product form's smooth constraints allow).
  static solver::AlmSolver::Options guide_solver(const solver::AlmSolver::Options& exact_solver);

  /// Solves the guide from the measured states (warm-started from its own last
  /// solution shifted by elapsed_steps) with the exact game's present θ, then
  /// writes the exact solve's start into `start`: x from the guide's inputs and
  /// the separators of `exact` (whose initial states must be `states`), y = 0 and
  /// the initial penalties. exact_solver's max_time and max_evaluations cap the
  /// guide's solve (what is left of the planner's budget). Returns the guide's
  /// stats.
  const solver::AlmStats& seed(const std::vector<Eigen::Vector4d>& states, int elapsed_steps,
                               const std::vector<double>& theta, game::GpgProblem& exact,
                               const solver::AlmSolver::Options& exact_solver,
                               solver::AlmIterate& start);

  /// The guide's planner (its predictions, for tests and pictures).
  GpgPlanner& planner() { return *planner_; }

 private:
  std::unique_ptr<GpgPlanner> planner_;
};

}  // namespace gpgstack::planning
