#include "planner_core.hpp"

#include "gpgstack/conversions/plan_fallback.hpp"
#include "gpgstack/conversions/plan_messages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gpgstack::planner {

PlannerCore::PlannerCore(const scenario::Scenario& scenario, int vehicle, const std::string& belief,
                         solver::LimitMode limits, const std::string& unshared_belief,
                         std::int64_t loaded_ns)
    : planner_(scenario.game, scenario.beliefs_of(vehicle, belief, unshared_belief),
               {.solver = solver::with_limit_mode(scenario.solver, limits)}),
      vehicle_(vehicle),
      composer_(planner_.definition(), vehicle, planner_.parameters(), loaded_ns),
      max_time_(planner_.solver_options().max_time) {
  plan_.vehicle_id = vehicle_;
  if (planning::checks_plans_by_default(scenario.game)) {
    gate_.emplace(planner_.definition(), vehicle_, planning::default_gate_options(scenario.game));
  }
}

void PlannerCore::apply_estimates(const messages::ParameterEstimates& estimates) {
  composer_.apply_estimates(estimates);
  planner_.set_parameters(composer_.theta());
}

void PlannerCore::set_shared(const std::vector<messages::VehicleParameters>& valid,
                             std::size_t count) {
  composer_.set_shared(valid, count);
  planner_.set_parameters(composer_.theta());
}

void PlannerCore::set_own_parameter(int index, double value) {
  composer_.set_own_parameter(index, value);
  planner_.set_parameters(composer_.theta());
}

const SolveOutcome& PlannerCore::solve(const messages::WorldState& world,
                                       std::optional<std::chrono::nanoseconds> budget) {
  conversions::from_world_state(planner_.definition(), world, state_);
  return solve(state_, world.cycle, world.stamp_ns, budget);
}

const SolveOutcome& PlannerCore::solve(const conversions::GameState& state, std::uint64_t cycle,
                                       std::int64_t world_stamp_ns,
                                       std::optional<std::chrono::nanoseconds> budget) {
  solver::AlmSolver::Options& options = planner_.solver_options();
  options.max_time = max_time_;
  if (budget) {
    const solver::Seconds b = std::max(solver::Seconds(0.0), solver::Seconds(*budget));
    options.max_time = std::min(max_time_, b);
  }
  // After missed cycles (a planner stopped or starved) the previous solution is
  // shifted by as many steps, or dropped once it is a horizon old.
  const std::uint64_t elapsed = last_cycle_ && cycle > *last_cycle_ ? cycle - *last_cycle_ : 1;
  const int steps = static_cast<int>(std::min<std::uint64_t>(elapsed, 1u << 20));
  last_cycle_ = cycle;
  outcome_.stats = planner_.plan(state.states, steps);
  outcome_.usable = false;
  outcome_.refused = false;
  outcome_.fallback = planning::PlanOutcome::Applied;
  const solver::AlmIterate& it = planner_.solution();
  conversions::fill_plan(planner_.problem(), vehicle_, it.x, outcome_.stats, plan_);
  plan_.vehicle_id = vehicle_;
  plan_.cycle = cycle;
  plan_.world_stamp_ns = world_stamp_ns;
  plan_.status = messages::PlanStatus::Solved;
  plan_.fallback_age = 0;
  for (messages::PredictedTrajectory& p : plan_.predictions) {
    p.parameter_source = composer_.source(p.vehicle_id);
    p.parameter_age_s = composer_.age_s(p.vehicle_id, world_stamp_ns);
  }
  const bool finite =
      it.x.allFinite() &&
      std::all_of(plan_.predictions.begin(), plan_.predictions.end(), [](const auto& p) {
        return std::all_of(p.states.begin(), p.states.end(),
                           [](double v) { return std::isfinite(v); });
      });
  if (!finite) {
    outcome_.reason = "the solve returned non-finite inputs or states";
  } else if (gate_) {
    // The gate's rule, as in the one-process closed loop: converged or stopped on
    // a limit, and the independent check passed. The applied plan has aged by the
    // cycles since the last solve (states lost or skipped in between).
    const planning::PlanGateDecision& d = gate_->decide(planner_, state.states, steps);
    outcome_.usable = d.outcome == planning::PlanOutcome::Applied;
    outcome_.refused = !outcome_.usable;
    outcome_.fallback = d.outcome;
    if (outcome_.usable) {
      outcome_.reason.clear();
    } else {
      outcome_.reason = planning::describe_refusal(planner_.definition(), d, outcome_.stats.status,
                                                   gate_->options().check.margin);
    }
  } else if (outcome_.stats.status != solver::SolverStatus::Converged) {
    outcome_.reason =
        "the solve did not converge: " + std::string(solver::to_string(outcome_.stats.status));
  } else {
    outcome_.usable = true;
    outcome_.reason.clear();
  }
  return outcome_;
}

void PlannerCore::forget_applied_plan() {
  if (gate_) gate_->forget_applied();
}

PlanFallback::PlanFallback(const game::GameDefinition& def, int vehicle,
                           planning::SafeStopOptions options)
    : def_(def), vehicle_(vehicle), options_(options), path_stop_(def.horizon) {}

void PlanFallback::published(const messages::Plan& plan) {
  last_ = plan;
  has_plan_ = true;
}

void PlanFallback::safe_stop_from(const Eigen::Vector4d& x0, std::uint64_t steps) {
  conversions::safe_stop(def_, vehicle_, x0, options_, out_);
  out_.fallback_age = has_plan_ ? last_.fallback_age + static_cast<std::uint32_t>(steps) : 0;
}

messages::Plan& PlanFallback::next(std::uint64_t cycle, std::int64_t world_stamp_ns,
                                   const std::optional<Eigen::Vector4d>& measured_state) {
  if (!has_plan_) {
    if (!measured_state)
      throw std::logic_error("planner fallback: no plan published yet and no state known");
    safe_stop_from(*measured_state, 0);
  } else {
    const std::uint64_t steps = cycle > last_.cycle ? cycle - last_.cycle : 1;
    out_ = last_;
    for (std::uint64_t k = 0;
         k < steps && conversions::has_solved_stage(out_, def_.fallback_stages); ++k)
      conversions::shift_plan(out_);
    if (!conversions::has_solved_stage(out_, def_.fallback_stages)) {
      if (!measured_state)
        stop(cycle, world_stamp_ns);
      else if (last_.status == messages::PlanStatus::SafeStop)
        safe_stop_from(*measured_state, steps);
      else  // used up: out_ is shifted to where its braking begins
        conversions::path_stop(def_, vehicle_, out_, *measured_state, options_, path_stop_, out_);
    }
    out_.fallback_age = last_.fallback_age + static_cast<std::uint32_t>(steps);
  }
  out_.vehicle_id = vehicle_;
  out_.cycle = cycle;
  out_.world_stamp_ns = world_stamp_ns;
  return out_;
}

messages::Plan& PlanFallback::stop_from(std::uint64_t cycle, std::int64_t world_stamp_ns,
                                        const Eigen::Vector4d& measured_state) {
  const std::uint64_t steps = has_plan_ && cycle > last_.cycle ? cycle - last_.cycle : 1;
  safe_stop_from(measured_state, steps);
  out_.vehicle_id = vehicle_;
  out_.cycle = cycle;
  out_.world_stamp_ns = world_stamp_ns;
  return out_;
}

messages::Plan& PlanFallback::stop(std::uint64_t cycle, std::int64_t world_stamp_ns) {
  if (!has_plan_) throw std::logic_error("planner fallback: no plan published yet");
  const std::uint64_t steps = cycle > last_.cycle ? cycle - last_.cycle : 1;
  Eigen::Vector4d x0;
  if (!conversions::predicted_state(last_, vehicle_, static_cast<int>(steps), x0))
    throw std::logic_error("planner fallback: the last plan predicts nothing of the vehicle");
  safe_stop_from(x0, steps);
  out_.vehicle_id = vehicle_;
  out_.cycle = cycle;
  out_.world_stamp_ns = world_stamp_ns;
  return out_;
}

}  // namespace gpgstack::planner
