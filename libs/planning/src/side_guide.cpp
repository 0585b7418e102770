#include "gpgstack/planning/side_guide.hpp"

#include "gpgstack/planning/gpg_planner.hpp"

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
  // The paper's ε and nose weight: the product form's defaults.
  g.collision.epsilon = game::CollisionSettings{}.epsilon;
  g.collision.nose_scale = game::CollisionSettings{}.nose_scale;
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
                                        solver::Seconds max_time, int max_evaluations,
                                        game::GpgProblem& exact, solver::Vec& start_x) {
  solver::AlmSolver::Options& mine = planner_->solver_options();
  mine.max_time = max_time;
  mine.max_evaluations = max_evaluations;
  planner_->set_parameters(theta);
  const solver::AlmStats& stats = planner_->plan(states, elapsed_steps);
  // The first stages of every player's inputs (both vectors are player-major,
  // stage by stage), the separators from the exact game's rollout of them.
  const solver::Vec& guide_x = planner_->solution().x;
  start_x.resize(exact.dimensions().n);  // no allocation once sized
  for (std::size_t p = 0; p < exact.definition().players.size(); ++p) {
    const int player = static_cast<int>(p);
    const solver::Index length =
        static_cast<solver::Index>(exact.layout().horizon) * exact.input_count(player);
    start_x.segment(exact.input_offset(player), length) =
        guide_x.segment(planner_->problem().input_offset(player), length);
  }
  exact.initialize_separators(start_x);
  return stats;
}

}  // namespace gpgstack::planning
