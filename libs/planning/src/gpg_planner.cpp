#include "gpgstack/planning/gpg_planner.hpp"

#include "gpgstack/planning/plan_shifter.hpp"

#include <algorithm>

namespace gpgstack::planning {

GpgPlanner::GpgPlanner(game::GameDefinition definition, std::vector<double> theta,
                       GpgPlannerOptions options)
    : problem_(std::move(definition)), options_(options), solver_(options.solver) {
  problem_.set_parameters(theta);
  iterate_.x = solver::Vec::Zero(problem_.dimensions().n);
}

void GpgPlanner::shift_warm_start() {
  const game::GameDefinition& def = problem_.definition();
  const int n_steps = def.horizon;
  for (std::size_t p = 0; p < def.players.size(); ++p)
    shift_stages(iterate_.x, problem_.input_offset(static_cast<int>(p)),
                 problem_.input_count(static_cast<int>(p)), n_steps, 0.0);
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
}

const solver::AlmStats& GpgPlanner::plan(const std::vector<Eigen::Vector4d>& states,
                                         int elapsed_steps) {
  problem_.set_initial_states(states);
  if (has_plan_ && elapsed_steps >= problem_.definition().horizon) {
    cold_start();
  } else if (has_plan_) {
    for (int k = 0; k < std::max(elapsed_steps, 1); ++k) shift_warm_start();
  }
  stats_ = solver_.solve(problem_, iterate_);
  has_plan_ = true;
  return stats_;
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
