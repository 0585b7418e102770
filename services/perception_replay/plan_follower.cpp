#include "plan_follower.hpp"

#include "gpgstack/conversions/plan_fallback.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <stdexcept>
#include <string>

namespace gpgstack::perception {

PlanFollower::PlanFollower(const game::GameDefinition& def, int vehicle)
    : def_(def), vehicle_(vehicle) {}

void PlanFollower::receive(const messages::Plan& plan) {
  if (plan.vehicle_id != vehicle_)
    throw std::invalid_argument("plan follower of vehicle " + std::to_string(vehicle_) +
                                " given the plan of vehicle " + std::to_string(plan.vehicle_id));
  if (plan_ && plan.cycle < plan_->cycle) return;  // older than the one held
  if (plan.status != messages::PlanStatus::Solved) ++counters_.fallback_plans;
  plan_ = plan;
}

Eigen::Vector2d PlanFollower::input(std::uint64_t cycle, const Eigen::Vector4d& x) {
  if (plan_ && cycle >= plan_->cycle) {
    const std::uint64_t stage = cycle - plan_->cycle;
    // The plan's stages while fewer than fallback_stages have gone since it was
    // solved, then braking: the contingency every plan was checked for.
    const int stages = conversions::stages_to_apply(*plan_, def_.fallback_stages);
    if (stage < static_cast<std::uint64_t>(stages)) {
      last_ = stage == 0 ? AppliedFrom::Plan : AppliedFrom::ShiftedPlan;
      ++(stage == 0 ? counters_.from_plan : counters_.from_shifted_plan);
      return {plan_->inputs[2 * stage], plan_->inputs[2 * stage + 1]};
    }
  }
  last_ = AppliedFrom::SafeStop;
  ++counters_.safe_stops;
  return planning::safe_stop_input(def_.vehicles[vehicle_], def_.ts, x, {});
}

}  // namespace gpgstack::perception
