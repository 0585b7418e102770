#include "gpgstack/car/contingency.hpp"

#include "gpgstack/car/braking_plans.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/planning/plan_shifter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::car {

void shift_plan(messages::Plan& plan) {
  const int n = plan.horizon;
  if (n < 1 || plan.inputs.size() != 2 * static_cast<std::size_t>(n))
    throw std::invalid_argument("shift plan: " + std::to_string(plan.inputs.size()) +
                                " inputs for horizon " + std::to_string(n));
  planning::shift_stages(Eigen::Map<Eigen::VectorXd>(plan.inputs.data(), plan.inputs.size()), 0, 2,
                         n, 0.0);
  for (messages::PredictedTrajectory& p : plan.predictions) {
    if (p.states.size() != 4 * (static_cast<std::size_t>(n) + 1))
      throw std::invalid_argument("shift plan: prediction of vehicle " +
                                  std::to_string(p.vehicle_id) + " has " +
                                  std::to_string(p.states.size()) + " entries");
    double* x = p.states.data();
    planning::shift_stages(Eigen::Map<Eigen::VectorXd>(x, p.states.size()), 0, 4, n + 1, 0.0);
    // The padded state: the one before it moved on at its speed and heading.
    const double* last = x + 4 * (n - 1);
    double* pad = x + 4 * n;
    pad[0] = last[0] + plan.step_time * last[3] * std::cos(last[2]);
    pad[1] = last[1] + plan.step_time * last[3] * std::sin(last[2]);
    pad[2] = last[2];
    pad[3] = last[3];
  }
  plan.status = messages::PlanStatus::FallbackShifted;
  ++plan.fallback_age;
}

int stages_to_apply(const messages::Plan& plan, int fallback_stages) {
  if (plan.status == messages::PlanStatus::SafeStop) return plan.horizon;
  return std::clamp(std::min(fallback_stages, plan.horizon) - static_cast<int>(plan.fallback_age),
                    0, plan.horizon);
}

bool has_solved_stage(const messages::Plan& plan, int fallback_stages) {
  return plan.status != messages::PlanStatus::SafeStop &&
         stages_to_apply(plan, fallback_stages) > 0;
}

ControlCounts& ControlCounts::operator+=(const ControlCounts& o) {
  from_plan += o.from_plan;
  from_shifted_plan += o.from_shifted_plan;
  safe_stops += o.safe_stops;
  from_fallback_plan += o.from_fallback_plan;
  return *this;
}

Contingency::Contingency(const game::GameDefinition& def, int vehicle,
                         planning::SafeStopOptions options)
    : def_(def), vehicle_(vehicle), options_(options), path_stop_(def.horizon) {
  if (vehicle < 0 || vehicle >= static_cast<int>(def.vehicles.size()))
    throw std::invalid_argument("contingency: the game has no vehicle " + std::to_string(vehicle));
  followed_plan_.vehicle_id = followed_stop_.vehicle_id = vehicle;
  const auto n = static_cast<std::size_t>(def.horizon);
  tail_inputs_.reserve(2 * n);
  tail_states_.reserve(4 * (n + 1));
  braking_inputs_.reserve(2 * n);
  braking_states_.reserve(4 * (n + 1));
}

void Contingency::follow(const messages::Plan& plan) {
  stop_followed_ = plan.status == messages::PlanStatus::SafeStop;
  followed() = plan;  // the same sizes as the last plan of its kind: no allocation
  has_plan_ = true;
  braking_ = false;
}

int steps_since(const std::optional<std::uint64_t>& last, std::uint64_t cycle) {
  const std::uint64_t steps = last && cycle > *last ? cycle - *last : 1;
  return static_cast<int>(std::min<std::uint64_t>(steps, 1u << 20));
}

int Contingency::steps_to(std::uint64_t cycle) const {
  return steps_since(has_plan_ ? std::optional(plan().cycle) : std::nullopt, cycle);
}

bool Contingency::can_shift_to(std::uint64_t cycle) const {
  if (!has_plan_ || !has_solved_stage(plan(), def_.fallback_stages)) return false;
  return stages_to_apply(plan(), def_.fallback_stages) > steps_to(cycle);
}

messages::Plan& Contingency::stamped(messages::Plan& out, int vehicle, std::uint64_t cycle,
                                     std::int64_t world_stamp_ns) {
  out.vehicle_id = vehicle;
  out.cycle = cycle;
  out.world_stamp_ns = world_stamp_ns;
  return out;
}

messages::Plan& Contingency::safe_stop_from(const Eigen::Vector4d& x0, std::uint64_t steps) {
  safe_stop(def_, vehicle_, x0, options_, stop_out_);
  stop_out_.fallback_age = has_plan_ ? plan().fallback_age + static_cast<std::uint32_t>(steps) : 0;
  return stop_out_;
}

messages::Plan& Contingency::shifted(std::uint64_t cycle, std::int64_t world_stamp_ns,
                                     const std::optional<Eigen::Vector4d>& measured) {
  if (!has_plan_) {
    if (!measured) throw std::logic_error("contingency: no plan followed yet and no state known");
    return stamped(safe_stop_from(*measured, 0), vehicle_, cycle, world_stamp_ns);
  }
  const auto steps = static_cast<std::uint64_t>(steps_to(cycle));
  const messages::Plan& followed = plan();
  if (followed.status != messages::PlanStatus::SafeStop) {
    shift_out_ = followed;  // sizes equal: no allocation
    for (std::uint64_t k = 0; k < steps && has_solved_stage(shift_out_, def_.fallback_stages); ++k)
      shift_plan(shift_out_);
    if (has_solved_stage(shift_out_, def_.fallback_stages)) {
      shift_out_.fallback_age = followed.fallback_age + static_cast<std::uint32_t>(steps);
      return stamped(shift_out_, vehicle_, cycle, world_stamp_ns);
    }
  }
  if (!measured) return stop_where_predicted(cycle, world_stamp_ns);
  if (followed.status == messages::PlanStatus::SafeStop) {
    safe_stop_from(*measured, steps);
  } else {  // used up: shift_out_ is shifted to where its braking begins
    path_stop(def_, vehicle_, shift_out_, *measured, options_, path_stop_, stop_out_);
    stop_out_.fallback_age = followed.fallback_age + static_cast<std::uint32_t>(steps);
  }
  return stamped(stop_out_, vehicle_, cycle, world_stamp_ns);
}

messages::Plan& Contingency::stop_from(std::uint64_t cycle, std::int64_t world_stamp_ns,
                                       const Eigen::Vector4d& measured) {
  return stamped(safe_stop_from(measured, static_cast<std::uint64_t>(steps_to(cycle))), vehicle_,
                 cycle, world_stamp_ns);
}

messages::Plan& Contingency::stop_where_predicted(std::uint64_t cycle,
                                                  std::int64_t world_stamp_ns) {
  if (!has_plan_) throw std::logic_error("contingency: no plan followed yet");
  const int steps = steps_to(cycle);
  Eigen::Vector4d x0;
  if (!predicted_state(plan(), vehicle_, steps, x0))
    throw std::logic_error("contingency: the plan followed predicts nothing of the vehicle");
  return stamped(safe_stop_from(x0, static_cast<std::uint64_t>(steps)), vehicle_, cycle,
                 world_stamp_ns);
}

void Contingency::rollout(const messages::Plan& plan, const Eigen::Vector4d& x0,
                          std::vector<double>& inputs) {
  const game::Vehicle& vehicle = def_.vehicles[static_cast<std::size_t>(vehicle_)];
  const int n = def_.horizon;
  if (plan.horizon != n || plan.inputs.size() != 2 * static_cast<std::size_t>(n))
    throw std::invalid_argument("contingency: a plan of horizon " + std::to_string(plan.horizon) +
                                " with " + std::to_string(plan.inputs.size()) +
                                " inputs in a game of horizon " + std::to_string(n));
  inputs.resize(2 * static_cast<std::size_t>(n));
  const int stages = stages_to_apply(plan, def_.fallback_stages);
  Eigen::Vector4d x = x0;
  for (int k = 0; k < stages; ++k) {
    const double* u = &plan.inputs[2 * static_cast<std::size_t>(k)];
    inputs[2 * static_cast<std::size_t>(k)] = u[0];
    inputs[2 * static_cast<std::size_t>(k) + 1] = u[1];
    x = game::rk4_step<double>(vehicle.dynamics, vehicle.dynamics_parameters, def_.ts, x, u);
  }
  if (stages == n) return;
  // Then braking along its path from where those stages leave the car.
  set_braking_path(def_, vehicle_, plan, stages, path_stop_);
  planning::path_stop_plan(vehicle, def_.ts, x, n - stages, options_, path_stop_, tail_inputs_,
                           tail_states_);
  std::copy(tail_inputs_.begin(), tail_inputs_.end(),
            inputs.begin() + 2 * static_cast<std::ptrdiff_t>(stages));
}

Eigen::Vector2d Contingency::input(std::uint64_t cycle, const Eigen::Vector4d& x) {
  if (has_plan_ && cycle >= plan().cycle) {
    const messages::Plan& plan = Contingency::plan();
    const std::uint64_t stage = cycle - plan.cycle;
    const int stages = stages_to_apply(plan, def_.fallback_stages);
    if (stage < static_cast<std::uint64_t>(stages)) {
      last_ = stage == 0 ? PlanOutcome::Applied : PlanOutcome::Shifted;
      ++(stage == 0 ? counts_.from_plan : counts_.from_shifted_plan);
      if (stage == 0 && plan.status != messages::PlanStatus::Solved) ++counts_.from_fallback_plan;
      return {plan.inputs[2 * stage], plan.inputs[2 * stage + 1]};
    }
    if (plan.status != messages::PlanStatus::SafeStop) {
      // Braking along the plan's path from where its stages ended: planned once,
      // from the state of its first step, as rollout() and the check have it.
      const std::uint64_t braking_step = stage - static_cast<std::uint64_t>(stages);
      if (!braking_ && braking_step == 0) {
        set_braking_path(def_, vehicle_, plan, stages, path_stop_);
        planning::path_stop_plan(def_.vehicles[static_cast<std::size_t>(vehicle_)], def_.ts, x,
                                 def_.horizon, options_, path_stop_, braking_inputs_,
                                 braking_states_);
        braking_ = true;
      }
      if (braking_ && braking_step < static_cast<std::uint64_t>(def_.horizon)) {
        last_ = PlanOutcome::SafeStop;
        ++counts_.safe_stops;
        return {braking_inputs_[2 * braking_step], braking_inputs_[2 * braking_step + 1]};
      }
    }
  }
  last_ = PlanOutcome::SafeStop;
  ++counts_.safe_stops;
  return planning::safe_stop_input(def_.vehicles[static_cast<std::size_t>(vehicle_)], def_.ts, x,
                                   options_);
}

}  // namespace gpgstack::car
