#pragma once
// What a vehicle applies when it has no new plan, on both sides of the plan topic
// (the planner publishes it, perception's vehicle controller applies the same
// thing when no plan arrives):
// - the last plan shifted by one step: stage k+1 becomes stage k; the padded last
//   stage has zero input and every prediction's padded state is the last one
//   moved on at constant velocity; fallback_age counts the shifts;
// - once a plan has been shifted GameDefinition::fallback_stages times the car
//   brakes along the plan's path (planning::PathStop, path_stop below). Every
//   plan is checked for that contingency before it is applied
//   (planning::PlanChecker's braking tail);
// - braking now, with no path to keep to (no plan yet, no world state, the gate's
//   choice): the safe stop (planning::safe_stop_plan).
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/planning/path_stop.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <Eigen/Core>

#include <algorithm>

namespace gpgstack::conversions {

/// Shifts `plan` by one step in place (status FallbackShifted, fallback_age + 1).
/// Does not allocate. Throws std::invalid_argument for a plan whose sizes do not
/// match its horizon.
void shift_plan(messages::Plan& plan);

/// How many of a plan's stages, from its cycle on, a car applies before it brakes
/// (the one rule of both sides): a safe stop's all of them (they brake); any
/// other's fallback_stages (GameDefinition::fallback_stages, at most its horizon)
/// less the shifts it has had.
inline int stages_to_apply(const messages::Plan& plan, int fallback_stages) {
  if (plan.status == messages::PlanStatus::SafeStop) return plan.horizon;
  return std::clamp(std::min(fallback_stages, plan.horizon) - static_cast<int>(plan.fallback_age),
                    0, plan.horizon);
}

/// Whether a plan shifted this many times still has a stage a car applies
/// before braking (stages_to_apply) and is not a safe stop.
inline bool has_solved_stage(const messages::Plan& plan, int fallback_stages) {
  return plan.status != messages::PlanStatus::SafeStop &&
         stages_to_apply(plan, fallback_stages) > 0;
}

/// A safe-stop plan of `vehicle` (index `vehicle_id` of `def`) from x0: status
/// SafeStop, its own prediction only, zero solver figures. Reuses the plan's
/// storage; the caller sets cycle, stamps and fallback_age.
void safe_stop(const game::GameDefinition& def, int vehicle_id, const Eigen::Vector4d& x0,
               const planning::SafeStopOptions& options, messages::Plan& plan);

/// Sets `stop`'s path to what a car braking after `plan`'s stage `from_stage`
/// keeps to: vehicle_id's own prediction in `plan` from that stage on, with the
/// plan's steering. Without a prediction of the vehicle (or of another size than
/// the plan's horizon), or a stage outside it, clears it (the safe stop) and
/// returns false.
bool set_braking_path(const game::GameDefinition& def, int vehicle_id, const messages::Plan& plan,
                      int from_stage, planning::PathStop& stop);

/// A safe-stop plan of `vehicle_id` from x0 that brakes along `path`'s own
/// predicted path from its stage 0 (`path`: that vehicle's plan, shifted so that
/// its stage 0 is where the braking begins), as planning::PathStop does; the safe
/// stop of safe_stop() when `path` has no prediction of the vehicle. `path` and
/// `plan` may be the same object. `stop` holds the path (reserve the horizon in
/// it: then nothing allocates). The caller sets cycle, stamps and fallback_age.
void path_stop(const game::GameDefinition& def, int vehicle_id, const messages::Plan& path,
               const Eigen::Vector4d& x0, const planning::SafeStopOptions& options,
               planning::PathStop& stop, messages::Plan& plan);

/// The state of `vehicle_id` predicted `steps` steps ahead in `plan` (clamped to
/// its horizon); nothing when the plan has no prediction of that vehicle.
bool predicted_state(const messages::Plan& plan, int vehicle_id, int steps, Eigen::Vector4d& out);

}  // namespace gpgstack::conversions
