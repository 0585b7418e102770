#include "gpgstack/planning/gpg_planner.hpp"

#include "gpgstack/planning/plan_shifter.hpp"

#include <algorithm>
#include <cmath>

namespace gpgstack::planning {

GpgPlanner::GpgPlanner(game::GameDefinition definition, std::vector<double> theta,
                       GpgPlannerOptions options)
    : problem_(std::move(definition)), options_(options), solver_(options.solver) {
  problem_.set_parameters(theta);
  // Full sizes from the start: a plan whose solves the budget skips still has a
  // complete iterate (the learner reads its multipliers and penalties).
  iterate_.x = solver::Vec::Zero(problem_.dimensions().n);
  solver::reset_duals(iterate_, problem_.dimensions(), options.solver);
  const game::GameLayout& layout = problem_.layout();
  old_references_.assign(static_cast<std::size_t>(layout.pairs * layout.horizon), {0.0, 0.0});
  const game::GameDefinition& def = problem_.definition();
  if (def.collision.model == game::CollisionModel::SeparatingHyperplane &&
      def.collision.guide.enabled) {
    guide_ = std::make_unique<SideGuide>(def, theta, options.solver);
    guided_ = iterate_;  // its full sizes, so that the solve loop does not allocate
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
  solver::reset_duals(iterate_, problem_.dimensions(), options_.solver);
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
  solver::AlmSolver::Options& o = solver_.options();
  PlanBudget left{o.max_time, o.max_evaluations};
  if (!guide_ || !solve_guided(states, elapsed_steps, left)) {
    if (left.exhausted()) {
      // The guide and its solve used the whole budget: the shifted plan, unsolved,
      // is the plan (the car checks it like any other).
      stats_ = {};
      stats_.status = left.time <= solver::Seconds(0.0) ? solver::SolverStatus::TimeLimit
                                                        : solver::SolverStatus::EvaluationLimit;
    } else {
      stats_ = solve_with_share(iterate_, 1.0, left);
    }
  }
  stats_.inner = left.used;
  stats_.elapsed = left.used_time;
  has_plan_ = true;
  return stats_;
}

void GpgPlanner::PlanBudget::spend(const solver::AlmStats& stats) {
  time -= stats.elapsed;
  evaluations -= stats.inner.evaluations();
  used += stats.inner;
  used_time += stats.elapsed;
}

solver::AlmStats GpgPlanner::solve_with_share(solver::AlmIterate& iterate, double share,
                                              PlanBudget& left) {
  solver::AlmSolver::Options& o = solver_.options();
  const solver::Seconds max_time = o.max_time;
  const int max_evaluations = o.max_evaluations;
  o.max_time = share * left.time;
  o.max_evaluations = std::max(1, static_cast<int>(share * left.evaluations));
  const solver::AlmStats stats = solver_.solve(problem_, iterate);
  o.max_time = max_time;
  o.max_evaluations = max_evaluations;
  left.spend(stats);
  return stats;
}

bool GpgPlanner::solve_guided(const std::vector<Eigen::Vector4d>& states, int elapsed_steps,
                              PlanBudget& left) {
  // The guide gets its share of the budget, the guided solve half of the rest:
  // if it cannot meet the constraints, the solve from the shifted plan keeps its
  // share.
  const game::SideGuideSettings& settings = problem_.definition().collision.guide;
  source_.guide_tried = true;
  source_.guide = guide_->seed(
      states, elapsed_steps, problem_.parameters(), settings.budget_share * left.time,
      std::max(1, static_cast<int>(settings.budget_share * left.evaluations)), problem_, guided_.x);
  left.spend(source_.guide);
  if (left.exhausted()) return false;
  solver::reset_duals(guided_, problem_.dimensions(), options_.solver);
  problem_.hold_separator_sides(guided_.x, settings.lock_half_width);
  const solver::AlmStats stats = solve_with_share(guided_, 0.5, left);
  problem_.release_separator_sides();
  const double tol = solver_.options().constraint_tolerance;
  source_.guided = stats.status != solver::SolverStatus::NotFinite && stats.delta <= tol &&
                   stats.delta_penalty <= tol;
  if (!source_.guided) return false;
  std::swap(iterate_, guided_);  // swaps the vectors' storage: no allocation
  stats_ = stats;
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
