#include "gpgstack/planning/plan_gate.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gpgstack::planning {

PlanGate::PlanGate(const game::GameDefinition& definition, int vehicle, PlanGateOptions options)
    : def_(definition), vehicle_(vehicle), options_(options), checker_(definition, options.check) {
  const bool player =
      std::find(def_.players.begin(), def_.players.end(), vehicle) != def_.players.end();
  if (!player)
    throw std::invalid_argument("plan gate: vehicle " + std::to_string(vehicle) +
                                " does not decide in the game");
  input_size_ = game::input_size(def_.vehicles[static_cast<std::size_t>(vehicle)].dynamics);
  applied_inputs_.assign(static_cast<std::size_t>(def_.horizon * input_size_), 0.0);
}

const PlanGateDecision& PlanGate::decide(GpgPlanner& planner,
                                         const std::vector<Eigen::Vector4d>& states) {
  const solver::AlmStats& stats = planner.stats();
  const game::GameLayout& layout = planner.problem().layout();
  decision_ = {};
  decision_.status_acceptable =
      stats.status == solver::SolverStatus::Converged || solver::is_limit(stats.status);
  bool pass = false;
  if (decision_.status_acceptable) {
    decision_.check =
        checker_.check(layout, states, planner.problem().held_inputs(), planner.solution().x);
    pass = decision_.check.passed;
    if (!pass) ++counts_.failed_check;
  } else {
    ++counts_.failed_status;
  }
  if (pass) {
    const solver::Vec& u = planner.solution().x;
    const solver::Index first = layout.input_index(vehicle_, 0);
    for (std::size_t i = 0; i < applied_inputs_.size(); ++i)
      applied_inputs_[i] = u[first + static_cast<solver::Index>(i)];
    has_applied_ = true;
    age_ = 0;
    decision_.outcome = PlanOutcome::Applied;
    ++counts_.applied;
    for (int i = 0; i < input_size_; ++i)
      decision_.input[i] = applied_inputs_[static_cast<std::size_t>(i)];
    return decision_;
  }
  // The last applied plan, one step older; without one, or once it is used up,
  // the safe stop.
  age_ = has_applied_ ? std::min(age_ + 1, def_.horizon) : def_.horizon;
  decision_.fallback_age = age_;
  if (age_ < def_.horizon) {
    decision_.outcome = PlanOutcome::Shifted;
    ++counts_.shifted;
    for (int i = 0; i < input_size_; ++i)
      decision_.input[i] = applied_inputs_[static_cast<std::size_t>(age_ * input_size_ + i)];
    return decision_;
  }
  decision_.outcome = PlanOutcome::SafeStop;
  ++counts_.safe_stops;
  safe_stop_plan(def_.vehicles[static_cast<std::size_t>(vehicle_)], def_.ts,
                 states[static_cast<std::size_t>(vehicle_)], def_.horizon, options_.safe_stop,
                 stop_inputs_, stop_states_);
  for (int i = 0; i < input_size_; ++i)
    decision_.input[i] = stop_inputs_[static_cast<std::size_t>(i)];
  return decision_;
}

}  // namespace gpgstack::planning
