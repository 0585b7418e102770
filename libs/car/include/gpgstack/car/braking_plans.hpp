#pragma once
// Braking plans in message form: the safe stop (brake now, steer back to the lane
// heading) and the braking along a plan's path (planning::PathStop), as the
// planner publishes them and the car's controller applies them.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/planning/path_stop.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <Eigen/Core>

namespace gpgstack::car {

/// A safe-stop plan of `vehicle` (index `vehicle_id` of `def`) from x0: status
/// SafeStop, its own prediction only, zero solver figures. Reuses the plan's
/// storage; the caller sets cycle, stamps and fallback_age. Throws
/// std::invalid_argument for a vehicle the game does not have.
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

}  // namespace gpgstack::car
