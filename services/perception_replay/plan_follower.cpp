#include "plan_follower.hpp"

#include "gpgstack/planning/safe_stop.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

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
    // solved (a shifted plan has fallback_age of them behind it; a safe stop's
    // stages all brake), then braking: the contingency every plan was checked for.
    const int stages =
        plan_->status == messages::PlanStatus::SafeStop
            ? plan_->horizon
            : std::clamp(def_.fallback_stages - static_cast<int>(plan_->fallback_age), 0,
                         plan_->horizon);
    if (stage < static_cast<std::uint64_t>(stages)) {
      last_ = stage == 0 ? AppliedFrom::Plan : AppliedFrom::ShiftedPlan;
      ++(stage == 0 ? counters_.from_plan : counters_.from_shifted_plan);
      return {plan_->inputs[2 * stage], plan_->inputs[2 * stage + 1]};
    }
  }
  last_ = AppliedFrom::SafeStop;
  ++counters_.safe_stops;
  std::vector<double> inputs, states;
  planning::safe_stop_plan(def_.vehicles[vehicle_], def_.ts, x, 1, {}, inputs, states);
  return {inputs[0], inputs[1]};
}

}  // namespace gpgstack::perception
