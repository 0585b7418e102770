#include "gpgstack/planning/side_guide.hpp"

#include "gpgstack/planning/gpg_planner.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gpgstack::planning {

game::GameDefinition SideGuide::guide_definition(const game::GameDefinition& exact) {
  if (exact.collision.model != game::CollisionModel::SeparatingHyperplane)
    throw std::invalid_argument(
        "side guide: the game's collision model is not "
        "separating_hyperplane");
  const int horizon =
      exact.collision.guide.horizon == 0 ? 2 * exact.horizon : exact.collision.guide.horizon;
  if (horizon < exact.horizon)
    throw std::invalid_argument("side guide: horizon " + std::to_string(horizon) +
                                " is shorter than the game's " + std::to_string(exact.horizon));
  game::GameDefinition g = exact;
  g.horizon = horizon;
  g.collision.model = game::CollisionModel::ProductForm;
  g.collision.epsilon = 1e-4;
  g.collision.nose_scale = 10.0;
  g.collision.guide.enabled = false;
  return g;
}

solver::AlmSolver::Options SideGuide::guide_solver(const solver::AlmSolver::Options& exact_solver) {
  solver::AlmSolver::Options o = exact_solver;
  o.quadratic_penalty.initial_penalty = 0.1;
  o.inner.direction = solver::Direction::GaussNewtonCg;
  return o;
}

SideGuide::SideGuide(const game::GameDefinition& exact, const std::vector<double>& theta,
                     const solver::AlmSolver::Options& exact_solver)
    : planner_(
          std::make_unique<GpgPlanner>(guide_definition(exact), theta,
                                       GpgPlannerOptions{.solver = guide_solver(exact_solver)})) {}

SideGuide::~SideGuide() = default;

const solver::AlmStats& SideGuide::seed(const std::vector<Eigen::Vector4d>& states,
                                        int elapsed_steps, const std::vector<double>& theta,
                                        game::GpgProblem& exact,
                                        const solver::AlmSolver::Options& exact_solver,
                                        solver::AlmIterate& start) {
  solver::AlmSolver::Options& mine = planner_->solver_options();
  // Its share of what is left of the plan's budget.
  const double share = exact.definition().collision.guide.budget_share;
  mine.max_time = share * exact_solver.max_time;
  mine.max_evaluations = std::max(1, static_cast<int>(share * exact_solver.max_evaluations));
  planner_->set_parameters(theta);
  const solver::AlmStats& stats = planner_->plan(states, elapsed_steps);
  // The first stages of every player's inputs (both vectors are player-major,
  // stage by stage), the separators from the exact game's rollout of them.
  const game::GameLayout& layout = exact.layout();
  const solver::Vec& guide_x = planner_->solution().x;
  start.x.resize(exact.dimensions().n);  // no allocation once sized
  for (std::size_t p = 0; p < exact.definition().players.size(); ++p) {
    const int player = static_cast<int>(p);
    const solver::Index length =
        static_cast<solver::Index>(layout.horizon) * exact.input_count(player);
    start.x.segment(exact.input_offset(player), length) =
        guide_x.segment(planner_->problem().input_offset(player), length);
  }
  exact.initialize_separators(start.x);
  const solver::ProblemDimensions d = exact.dimensions();
  start.y.setZero(d.m);
  start.sigma.setConstant(d.m, exact_solver.alm_penalty.initial_penalty);
  start.sigma_penalty.setConstant(d.p, exact_solver.quadratic_penalty.initial_penalty);
  return stats;
}

}  // namespace gpgstack::planning
