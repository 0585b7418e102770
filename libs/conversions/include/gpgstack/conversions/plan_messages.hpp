#pragma once
// A solved game as a plan message, and parameter vectors θ as estimate messages
// and back: the planner and the learner services publish through these, and the
// planner applies the learner's estimates through them.
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <vector>

namespace gpgstack::conversions {

/// Fills the plan of `vehicle` (a player of `problem`) from the game's decision
/// vector u: its inputs (N × 2), every vehicle's predicted states under u, and the
/// solver figures. Reuses the plan's storage (no allocation once it has its
/// sizes); the caller sets ids, cycle, stamps and status. Throws
/// std::invalid_argument when `vehicle` is not a player or u has the wrong size.
void fill_plan(game::GpgProblem& problem, int vehicle, const solver::Vec& u,
               const solver::AlmStats& stats, messages::Plan& plan);

/// The estimates of every human vehicle's parameters in θ, and of every
/// autonomous car with entries in `learned` (one whose shared parameters are
/// missing): a ParameterEstimate per vehicle with its entries of θ in parameter
/// order; `learned` lists which of them the global indices `learned` cover.
void fill_estimates(const game::GameDefinition& def, const std::vector<double>& theta,
                    const std::vector<int>& learned, messages::ParameterEstimates& out);

/// Empty when the estimates fit the game, else the first problem, named: a vehicle
/// the game does not have or that is no player (an obstacle), a parameter count
/// that differs from the game's, a non-finite value. Allocates only to name one.
std::string estimates_problem(const game::GameDefinition& def,
                              const messages::ParameterEstimates& in);

/// Writes the estimates into θ (the full vector of the game). Throws
/// std::invalid_argument with estimates_problem() when there is one; θ is
/// unchanged then.
void apply_estimates(const game::GameDefinition& def, const messages::ParameterEstimates& in,
                     std::vector<double>& theta);

}  // namespace gpgstack::conversions
