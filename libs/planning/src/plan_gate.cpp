#include "gpgstack/planning/plan_gate.hpp"

#include "gpgstack/game/dynamics.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace gpgstack::planning {

bool checks_plans_by_default(const game::GameDefinition& def) {
  return def.collision.model != game::CollisionModel::ProductForm;
}

double plan_check_margin(const game::GameDefinition& def) {
  return checks_plans_by_default(def) ? def.collision.margin : 0.0;
}

PlanGateOptions default_gate_options(const game::GameDefinition& def) {
  PlanGateOptions options;
  options.check.margin = plan_check_margin(def);
  return options;
}

std::string describe_refusal(const game::GameDefinition& def, const PlanGateDecision& decision,
                             solver::SolverStatus status, double margin) {
  if (!decision.status_acceptable)
    return "the plan was refused: the solve ended " + std::string(solver::to_string(status));
  const PlanCheckResult& c = decision.check;
  const auto name = [&](int v) {
    return v >= 0 ? def.vehicles[static_cast<std::size_t>(v)].name : std::string("?");
  };
  char figures[128];
  std::snprintf(figures, sizeof figures, "%.3f m apart at %.2f s%s (margin %.2f m)", c.min_distance,
                c.time_s, c.while_braking ? ", braking after the plan" : "", margin);
  return "the plan failed the independent check: " + name(c.vehicle_a) + " and " +
         name(c.vehicle_b) + " " + figures;
}

PlanGate::PlanGate(const game::GameDefinition& definition, int vehicle, PlanGateOptions options)
    : def_(definition),
      vehicle_(vehicle),
      options_(options),
      checker_(definition, options.check),
      path_stop_(definition.horizon) {
  const bool player =
      std::find(def_.players.begin(), def_.players.end(), vehicle) != def_.players.end();
  if (!player)
    throw std::invalid_argument("plan gate: vehicle " + std::to_string(vehicle) +
                                " does not decide in the game");
  input_size_ = game::input_size(def_.vehicles[static_cast<std::size_t>(vehicle)].dynamics);
  applied_inputs_.assign(static_cast<std::size_t>(def_.horizon * input_size_), 0.0);
  shifted_inputs_.assign(applied_inputs_.size(), 0.0);
  applied_states_.assign(4 * (static_cast<std::size_t>(def_.horizon) + 1), 0.0);
  // The candidate's safe stop is shorter than the horizon: no decision allocates.
  tail_inputs_.reserve(2 * static_cast<std::size_t>(def_.horizon));
  tail_states_.reserve(4 * (static_cast<std::size_t>(def_.horizon) + 1));
}

void PlanGate::forget_applied() { has_applied_ = false; }

void PlanGate::braking_after(const Eigen::Vector4d& x0, int stages) {
  // The shifted plan's first `stages` stages, then the safe stop from where they
  // leave the car: what it does if no newer plan comes (the braking tail goes on).
  const game::Vehicle& vehicle = def_.vehicles[static_cast<std::size_t>(vehicle_)];
  Eigen::Vector4d x = x0;
  for (int k = 0; k < stages; ++k) {
    const double* u = &applied_inputs_[static_cast<std::size_t>((age_ + k) * input_size_)];
    std::copy(u, u + input_size_, &shifted_inputs_[static_cast<std::size_t>(k * input_size_)]);
    x = game::rk4_step<double>(vehicle.dynamics, vehicle.dynamics_parameters, def_.ts, x, u);
  }
  if (stages == def_.horizon) return;
  // Then braking along the applied plan's path from where those stages end on it.
  const int from = age_ + stages;
  path_stop_.set_path(applied_states_.data() + 4 * static_cast<std::size_t>(from), 4,
                      input_size_ >= 2
                          ? &applied_inputs_[static_cast<std::size_t>(from * input_size_ + 1)]
                          : nullptr,
                      static_cast<std::size_t>(input_size_), def_.horizon - from, def_.ts);
  path_stop_plan(vehicle, def_.ts, x, def_.horizon - stages, options_.safe_stop, path_stop_,
                 tail_inputs_, tail_states_);
  for (int k = stages; k < def_.horizon; ++k)
    for (int i = 0; i < input_size_; ++i)
      shifted_inputs_[static_cast<std::size_t>(k * input_size_ + i)] =
          tail_inputs_[static_cast<std::size_t>((k - stages) * 2 + i)];
}

const PlanGateDecision& PlanGate::decide(GpgPlanner& planner,
                                         const std::vector<Eigen::Vector4d>& states, int steps) {
  if (steps < 1)
    throw std::invalid_argument("plan gate: " + std::to_string(steps) +
                                " steps since the last decision (at least 1)");
  const solver::AlmStats& stats = planner.stats();
  const game::GameLayout& layout = planner.problem().layout();
  const std::vector<Eigen::Vector2d>& held = planner.problem().held_inputs();
  const int stages = def_.fallback_stages;
  decision_ = {};
  decision_.status_acceptable =
      stats.status == solver::SolverStatus::Converged || solver::is_limit(stats.status);
  bool pass = false;
  if (decision_.status_acceptable) {
    decision_.check =
        checker_.check(layout, states, held, planner.solution().x, {vehicle_, stages});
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
    // Its path, as the check just rolled it out, for the braking along it when it
    // is shifted (braking_after). Sizes equal: no allocation.
    applied_states_ = checker_.tail_vehicle_path();
    has_applied_ = true;
    age_ = 0;
    decision_.outcome = PlanOutcome::Applied;
    ++counts_.applied;
    for (int i = 0; i < input_size_; ++i)
      decision_.input[i] = applied_inputs_[static_cast<std::size_t>(i)];
    return decision_;
  }
  // The fallbacks: the last applied plan `steps` older (its stages while fewer
  // than fallback_stages have gone, then braking), and braking now. Each is
  // checked against the other vehicles' motion as the new solve predicts it, with
  // its braking tail; the shifted plan is used if it passes, else braking if that
  // passes, else whichever keeps the pairs farther apart. (Without a usable
  // prediction, the shifted plan while it lasts.)
  age_ = has_applied_ ? std::min(age_ + steps, stages) : stages;
  decision_.fallback_age = age_;
  const game::Vehicle& vehicle = def_.vehicles[static_cast<std::size_t>(vehicle_)];
  const Eigen::Vector4d& x0 = states[static_cast<std::size_t>(vehicle_)];
  safe_stop_plan(vehicle, def_.ts, x0, def_.horizon, options_.safe_stop, stop_inputs_,
                 stop_states_);
  const solver::Vec& u = planner.solution().x;
  const bool shifted_available = age_ < stages;
  bool use_shifted = shifted_available;
  if (u.allFinite()) {
    const int n_in = input_size_, horizon = def_.horizon;
    const solver::Index first = layout.input_index(vehicle_, 0);
    double shifted_distance = -std::numeric_limits<double>::infinity();
    bool shifted_passes = false;
    if (shifted_available) {
      braking_after(x0, stages - age_);
      candidate_ = u;
      for (int k = 0; k < horizon * n_in; ++k)
        candidate_[first + k] = shifted_inputs_[static_cast<std::size_t>(k)];
      const PlanCheckResult& r =
          checker_.check(layout, states, held, candidate_, {vehicle_, stages - age_});
      shifted_passes = r.passed;
      shifted_distance = r.min_distance;
    }
    if (!shifted_passes) {
      candidate_ = u;
      for (int k = 0; k < horizon; ++k)
        for (int i = 0; i < n_in; ++i)
          candidate_[first + k * n_in + i] = stop_inputs_[static_cast<std::size_t>(k * 2 + i)];
      const PlanCheckResult& r = checker_.check(layout, states, held, candidate_, {vehicle_, 0});
      use_shifted = shifted_available && !r.passed && shifted_distance >= r.min_distance;
    }
  }
  if (use_shifted) {
    decision_.outcome = PlanOutcome::Shifted;
    ++counts_.shifted;
    for (int i = 0; i < input_size_; ++i)
      decision_.input[i] = applied_inputs_[static_cast<std::size_t>(age_ * input_size_ + i)];
    return decision_;
  }
  // Braking from now on: nothing is left to shift (the car brakes until a new plan
  // passes).
  forget_applied();
  decision_.outcome = PlanOutcome::SafeStop;
  ++counts_.safe_stops;
  for (int i = 0; i < input_size_; ++i)
    decision_.input[i] = stop_inputs_[static_cast<std::size_t>(i)];
  return decision_;
}

}  // namespace gpgstack::planning
