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
//   guide.seed(states, 1, exact.parameters(), max_time, max_evaluations, exact, x);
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
  /// solution shifted by elapsed_steps) with the exact game's present θ, within
  /// max_time and max_evaluations, then writes the exact solve's start into
  /// `start_x`: the first stages of the guide's inputs, and the separators of
  /// `exact` (whose initial states must be `states`) at the best separating axes
  /// of the poses they give. Returns the guide's stats.
  const solver::AlmStats& seed(const std::vector<Eigen::Vector4d>& states, int elapsed_steps,
                               const std::vector<double>& theta, solver::Seconds max_time,
                               int max_evaluations, game::GpgProblem& exact, solver::Vec& start_x);

  /// The guide's planner (its predictions, for tests and pictures).
  GpgPlanner& planner() { return *planner_; }

 private:
  std::unique_ptr<GpgPlanner> planner_;
};

}  // namespace gpgstack::planning
