#include "gpgstack/planning/gpg_planner.hpp"

#include "gpgstack/planning/plan_shifter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace gpgstack::planning {

GpgPlanner::GpgPlanner(game::GameDefinition definition, std::vector<double> theta,
                       GpgPlannerOptions options)
    : problem_(std::move(definition)), options_(options), solver_(options.solver) {
  problem_.set_parameters(theta);
  // Full sizes from the start: a plan whose solves the budget skips still has a
  // complete iterate (the learner reads its multipliers and penalties).
  const solver::ProblemDimensions dims = problem_.dimensions();
  iterate_.x = solver::Vec::Zero(dims.n);
  iterate_.y = solver::Vec::Zero(dims.m);
  iterate_.sigma = solver::Vec::Constant(dims.m, options.solver.alm_penalty.initial_penalty);
  iterate_.sigma_penalty =
      solver::Vec::Constant(dims.p, options.solver.quadratic_penalty.initial_penalty);
  const game::GameLayout& layout = problem_.layout();
  old_references_.assign(static_cast<std::size_t>(layout.pairs * layout.horizon), {0.0, 0.0});
  const game::GameDefinition& def = problem_.definition();
  if (def.collision.model == game::CollisionModel::SeparatingHyperplane &&
      def.collision.guide.enabled) {
    guide_ = std::make_unique<SideGuide>(def, theta, options.solver);
    guided_.x = solver::Vec::Zero(problem_.dimensions().n);
    guided_.y = solver::Vec::Zero(problem_.dimensions().m);
    guided_.sigma = solver::Vec::Zero(problem_.dimensions().m);
    guided_.sigma_penalty = solver::Vec::Zero(problem_.dimensions().p);
  }
}

void GpgPlanner::shift_warm_start() {
  const game::GameDefinition& def = problem_.definition();
  const int n_steps = def.horizon;
  for (std::size_t p = 0; p < def.players.size(); ++p)
    shift_stages(iterate_.x, problem_.input_offset(static_cast<int>(p)),
                 problem_.input_count(static_cast<int>(p)), n_steps, 0.0);
  // Separators (exact collision model): the new last stage starts from the
  // separator of the stage before it, the best guess without a solve.
  const game::GameLayout& layout = problem_.layout();
  if (layout.separator_variables > 0 && layout.pairs > 0) {
    const solver::Index block =
        static_cast<solver::Index>(layout.pairs) * layout.separator_variables;
    shift_stages(iterate_.x, layout.separator_offset, block, n_steps, 0.0);
    if (n_steps > 1)
      iterate_.x.segment(layout.separator_index(n_steps - 1, 0), block) =
          iterate_.x.segment(layout.separator_index(n_steps - 2, 0), block);
  }
  // g and h are stage-major: one block per stage.
  const solver::ProblemDimensions d = problem_.dimensions();
  const solver::Index road_block = d.m / n_steps, collision_block = d.p / n_steps;
  if (options_.warm_start_multipliers) {
    shift_stages(iterate_.y, 0, road_block, n_steps, 0.0);
  } else {
    iterate_.y.setZero();
  }
  if (options_.warm_start_penalties) {
    shift_stages(iterate_.sigma, 0, road_block, n_steps,
                 options_.solver.alm_penalty.initial_penalty);
    shift_stages(iterate_.sigma_penalty, 0, collision_block, n_steps,
                 options_.solver.quadratic_penalty.initial_penalty);
  } else {
    iterate_.sigma.setConstant(options_.solver.alm_penalty.initial_penalty);
    iterate_.sigma_penalty.setConstant(options_.solver.quadratic_penalty.initial_penalty);
  }
}

void GpgPlanner::cold_start() {
  iterate_.x.setZero();
  iterate_.y.setZero();
  iterate_.sigma.setConstant(options_.solver.alm_penalty.initial_penalty);
  iterate_.sigma_penalty.setConstant(options_.solver.quadratic_penalty.initial_penalty);
  problem_.initialize_separators(iterate_.x);
}

void GpgPlanner::keep_separator_references() {
  const game::GameLayout& layout = problem_.layout();
  for (int k = 0; k < layout.horizon; ++k)
    for (int q = 0; q < layout.pairs; ++q) {
      const double* m = problem_.evaluator().separator_reference(k, q);
      old_references_[static_cast<std::size_t>(k * layout.pairs + q)] = {m[0], m[1]};
    }
}

void GpgPlanner::rebase_separators(int elapsed_steps) {
  // The line of a separator is n·y = n·m + s; the new reference m' of the stage
  // it moved to keeps the same line with s' = s + n·(m − m').
  const game::GameLayout& layout = problem_.layout();
  for (int k = 0; k < layout.horizon; ++k) {
    const int source = std::min(k + elapsed_steps, layout.horizon - 1);
    for (int q = 0; q < layout.pairs; ++q) {
      const solver::Index at = layout.separator_index(k, q);
      const auto& m = old_references_[static_cast<std::size_t>(source * layout.pairs + q)];
      const double* now = problem_.evaluator().separator_reference(k, q);
      const double phi = iterate_.x[at];
      iterate_.x[at + 1] += std::cos(phi) * (m[0] - now[0]) + std::sin(phi) * (m[1] - now[1]);
    }
  }
}

const solver::AlmStats& GpgPlanner::plan(const std::vector<Eigen::Vector4d>& states,
                                         int elapsed_steps) {
  // Only the separating lines have reference points to re-express (OBCA's duals
  // are in the vehicles' own frames).
  const bool separators =
      problem_.definition().collision.model == game::CollisionModel::SeparatingHyperplane;
  source_.guided = source_.guide_tried = false;
  if (separators && has_plan_) keep_separator_references();
  problem_.set_initial_states(states);
  if (!has_plan_) {
    problem_.initialize_separators(iterate_.x);
  } else if (elapsed_steps >= problem_.definition().horizon) {
    cold_start();
  } else {
    const int steps = std::max(elapsed_steps, 1);
    for (int k = 0; k < steps; ++k) shift_warm_start();
    if (separators) rebase_separators(steps);
  }
  solver::WorkCounters work;  // of the solves whose plan is not the one kept
  if (guide_ && solve_guided(states, elapsed_steps, work)) {
    has_plan_ = true;
    return stats_;
  }
  const solver::Seconds spent =
      source_.guide_tried ? stats_.elapsed + source_.guide.elapsed : solver::Seconds(0.0);
  solver::AlmSolver::Options& o = solver_.options();
  const solver::Seconds max_time = o.max_time;
  const int max_evaluations = o.max_evaluations;
  if (work.evaluations() >= max_evaluations || spent >= max_time) {
    // The guide and its solve used the whole budget: the shifted plan, unsolved,
    // is the plan (the gate checks it like any other).
    stats_ = {};
    stats_.status =
        spent >= max_time ? solver::SolverStatus::TimeLimit : solver::SolverStatus::EvaluationLimit;
  } else {
    o.max_time = max_time - spent;
    o.max_evaluations = max_evaluations - work.evaluations();
    stats_ = solver_.solve(problem_, iterate_);
    o.max_time = max_time;
    o.max_evaluations = max_evaluations;
  }
  stats_.inner += work;
  stats_.elapsed += spent;
  has_plan_ = true;
  return stats_;
}

bool GpgPlanner::solve_guided(const std::vector<Eigen::Vector4d>& states, int elapsed_steps,
                              solver::WorkCounters& work) {
  // The guide and the guided solve share the plan's budget (the service's
  // deadline-derived max_time, the evaluation limit) with the fallback solve.
  solver::AlmSolver::Options& o = solver_.options();
  const solver::Seconds max_time = o.max_time;
  const int max_evaluations = o.max_evaluations;
  source_.guide_tried = true;
  source_.guide = guide_->seed(states, elapsed_steps, problem_.parameters(), problem_, o, guided_);
  work = source_.guide.inner;
  if (work.evaluations() >= max_evaluations || source_.guide.elapsed >= max_time) {
    stats_ = {};  // nothing left for the guided solve
    return false;
  }
  // Half of what is left: a guided solve that cannot meet the constraints must
  // leave the solve from the shifted plan its share.
  o.max_time = 0.5 * (max_time - source_.guide.elapsed);
  o.max_evaluations = std::max(1, (max_evaluations - work.evaluations()) / 2);
  problem_.hold_separator_sides(guided_.x, problem_.definition().collision.guide.lock_half_width);
  stats_ = solver_.solve(problem_, guided_);
  problem_.release_separator_sides();
  o.max_time = max_time;
  o.max_evaluations = max_evaluations;
  const double tol = o.constraint_tolerance;
  source_.guided = stats_.status != solver::SolverStatus::NotFinite && stats_.delta <= tol &&
                   stats_.delta_penalty <= tol;
  if (!source_.guided) {
    work += stats_.inner;
    return false;
  }
  std::swap(iterate_, guided_);  // swaps the vectors' storage: no allocation
  stats_.inner += work;
  stats_.elapsed += source_.guide.elapsed;
  return true;
}

Eigen::Vector2d GpgPlanner::first_input(int player) const {
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  const solver::Index off = problem_.input_offset(player);
  for (int i = 0; i < problem_.input_count(player); ++i) u[i] = iterate_.x[off + i];
  return u;
}

const std::vector<Eigen::Vector4d>& GpgPlanner::predicted_states(int vehicle) {
  return problem_.trajectory(iterate_.x, vehicle);
}

}  // namespace gpgstack::planning
