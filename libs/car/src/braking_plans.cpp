#include "gpgstack/car/braking_plans.hpp"

#include "gpgstack/game/dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::car {

namespace {

const game::Vehicle& vehicle_of(const game::GameDefinition& def, int vehicle_id) {
  if (vehicle_id < 0 || vehicle_id >= static_cast<int>(def.vehicles.size()))
    throw std::invalid_argument("braking plan: the game has no vehicle " +
                                std::to_string(vehicle_id));
  return def.vehicles[static_cast<std::size_t>(vehicle_id)];
}

/// Fills `plan` with the vehicle braking from x0 along `stop`'s path (none: the
/// safe stop).
void braking_plan(const game::GameDefinition& def, int vehicle_id, const Eigen::Vector4d& x0,
                  const planning::SafeStopOptions& options, planning::PathStop& stop,
                  messages::Plan& plan) {
  const game::Vehicle& vehicle = vehicle_of(def, vehicle_id);
  plan.vehicle_id = vehicle_id;
  plan.status = messages::PlanStatus::SafeStop;
  plan.horizon = def.horizon;
  plan.step_time = def.ts;
  plan.predictions.resize(1);
  plan.predictions[0].vehicle_id = vehicle_id;
  planning::path_stop_plan(vehicle, def.ts, x0, def.horizon, options, stop, plan.inputs,
                           plan.predictions[0].states);
  plan.solver = messages::SolverFigures{};
}

}  // namespace

void safe_stop(const game::GameDefinition& def, int vehicle_id, const Eigen::Vector4d& x0,
               const planning::SafeStopOptions& options, messages::Plan& plan) {
  planning::PathStop none;  // no path: holds nothing, allocates nothing
  braking_plan(def, vehicle_id, x0, options, none, plan);
}

bool set_braking_path(const game::GameDefinition& def, int vehicle_id, const messages::Plan& plan,
                      int from_stage, planning::PathStop& stop) {
  const game::Vehicle& vehicle = vehicle_of(def, vehicle_id);
  const messages::PredictedTrajectory* own = nullptr;
  for (const messages::PredictedTrajectory& p : plan.predictions)
    if (p.vehicle_id == vehicle_id) own = &p;
  const int n = plan.horizon;
  if (own == nullptr || n < 1 || from_stage < 0 || from_stage > n ||
      own->states.size() != 4 * (static_cast<std::size_t>(n) + 1) ||
      plan.inputs.size() != 2 * static_cast<std::size_t>(n)) {
    stop.clear_path();
    return false;
  }
  const auto k = static_cast<std::size_t>(from_stage);
  stop.set_path(own->states.data() + 4 * k, 4,
                game::input_size(vehicle.dynamics) >= 2 ? plan.inputs.data() + 2 * k + 1 : nullptr,
                2, n - from_stage, def.ts);
  return true;
}

void path_stop(const game::GameDefinition& def, int vehicle_id, const messages::Plan& path,
               const Eigen::Vector4d& x0, const planning::SafeStopOptions& options,
               planning::PathStop& stop, messages::Plan& plan) {
  // The path is taken before `plan` is written: the two may be one object.
  set_braking_path(def, vehicle_id, path, 0, stop);
  braking_plan(def, vehicle_id, x0, options, stop, plan);
}

bool predicted_state(const messages::Plan& plan, int vehicle_id, int steps, Eigen::Vector4d& out) {
  for (const messages::PredictedTrajectory& p : plan.predictions) {
    if (p.vehicle_id != vehicle_id) continue;
    const std::size_t count = p.states.size() / 4;
    if (count == 0) return false;
    const std::size_t k =
        std::min<std::size_t>(static_cast<std::size_t>(std::max(steps, 0)), count - 1);
    out = Eigen::Vector4d(p.states[4 * k], p.states[4 * k + 1], p.states[4 * k + 2],
                          p.states[4 * k + 3]);
    return true;
  }
  return false;
}

}  // namespace gpgstack::car
