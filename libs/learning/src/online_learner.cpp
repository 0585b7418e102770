#include "gpgstack/learning/online_learner.hpp"

#include "gpgstack/solver/status.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gpgstack::learning {

OnlineLearner::OnlineLearner(std::shared_ptr<const game::GameDefinition> def,
                             std::shared_ptr<const game::GameLayout> layout,
                             OnlineLearnerOptions options)
    : options_(std::move(options)),
      problem_(std::move(def), std::move(layout), options_.problem),
      solver_(options_.solver) {}

OnlineLearner::Update OnlineLearner::observe(Observation observation,
                                             const std::vector<double>& theta_now) {
  history_.push_front(std::move(observation));
  if (static_cast<int>(history_.size()) > options_.problem.observations) history_.pop_back();
  Update out;
  out.theta = theta_now;
  if (static_cast<int>(history_.size()) < options_.problem.observations) return out;

  std::vector<const Observation*> obs;
  for (const Observation& o : history_) obs.push_back(&o);
  problem_.set_data(theta_now, obs);
  // Each update starts afresh from the GPG's solution: y = 0 and Σ initial (empty).
  iterate_.x = problem_.warm_start(options_.negate_multipliers);
  if (options_.fit_bound_multipliers) problem_.fit_bound_multipliers(iterate_.x);
  if (std::isfinite(options_.inactive_threshold))
    problem_.pin_inactive_multipliers(iterate_.x, options_.inactive_threshold);
  iterate_.y.resize(0);
  iterate_.sigma.resize(0);
  iterate_.sigma_penalty.resize(0);
  out.stats = solver_.solve(problem_, iterate_);
  out.theta = problem_.parameters(iterate_.x);
  out.residual = problem_.stationarity_residual(iterate_.x, 0);
  out.updated = true;
  if (!options_.apply_unconverged && out.stats.status != solver::SolverStatus::Converged) {
    out.theta = theta_now;
    out.kept = true;
  }
  return out;
}

std::string OnlineLearner::rejection(const Update& update, std::size_t parameters) {
  const std::vector<double>& theta = update.theta;
  if (theta.size() != parameters ||
      !std::all_of(theta.begin(), theta.end(), [](double v) { return std::isfinite(v); }))
    return "the update's estimate is not finite: the previous estimate is kept";
  if (!std::isfinite(update.residual))
    return "the update's residual is not finite: the previous estimate is kept";
  if (update.kept)
    return "the update did not converge (" + std::string(solver::to_string(update.stats.status)) +
           " after " + std::to_string(update.stats.outer_iterations) +
           " outer iterations): the previous estimate is kept";
  return {};
}

}  // namespace gpgstack::learning
