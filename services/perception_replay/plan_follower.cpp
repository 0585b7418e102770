#include "plan_follower.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::perception {

const char* to_string(PlanRefusal r) {
  switch (r) {
    case PlanRefusal::None: return "none";
    case PlanRefusal::Shape: return "not the game's horizon and step";
    case PlanRefusal::OutOfBounds: return "inputs outside the car's bounds";
    case PlanRefusal::Cycle: return "cycle neither current, next, nor within the fallback stages";
    case PlanRefusal::Stamp: return "stamp off this clock";
  }
  return "unknown";
}

FollowerCounters& FollowerCounters::operator+=(const FollowerCounters& o) {
  car::ControlCounts::operator+=(o);
  fallback_plans += o.fallback_plans;
  refused_shape += o.refused_shape;
  refused_out_of_bounds += o.refused_out_of_bounds;
  refused_cycle += o.refused_cycle;
  refused_stamp += o.refused_stamp;
  return *this;
}

PlanFollower::PlanFollower(const game::GameDefinition& def, int vehicle,
                           PlanFollowerOptions options)
    : def_(def), vehicle_(vehicle), options_(options), contingency_(def, vehicle) {}

FollowerCounters PlanFollower::counters() const {
  FollowerCounters c = counters_;
  static_cast<car::ControlCounts&>(c) = contingency_.counts();
  return c;
}

PlanRefusal PlanFollower::check(const messages::Plan& plan, std::uint64_t current_cycle,
                                std::int64_t now_ns) const {
  const game::Vehicle& car = def_.vehicles[static_cast<std::size_t>(vehicle_)];
  const std::size_t n_in = car.input_lower.size();
  if (plan.horizon != def_.horizon || std::abs(plan.step_time - def_.ts) > 1e-9 ||
      plan.inputs.size() != 2 * static_cast<std::size_t>(def_.horizon))
    return PlanRefusal::Shape;
  for (std::size_t k = 0; k < static_cast<std::size_t>(def_.horizon); ++k)
    for (std::size_t i = 0; i < 2; ++i) {
      const double u = plan.inputs[2 * k + i];
      // Inputs the car does not have (the second of a double integrator) are 0.
      const double lo = i < n_in ? car.input_lower[i] : 0.0;
      const double hi = i < n_in ? car.input_upper[i] : 0.0;
      if (!(u >= lo - options_.input_tolerance && u <= hi + options_.input_tolerance))
        return PlanRefusal::OutOfBounds;
    }
  // The next cycle: the planner's safe stop for a missing state. Older than
  // fallback_stages: nothing of it would be applied any more.
  const auto stages = static_cast<std::uint64_t>(def_.fallback_stages);
  if (plan.cycle > current_cycle + 1 || plan.cycle + stages <= current_cycle)
    return PlanRefusal::Cycle;
  const std::int64_t skew = options_.max_stamp_skew.count();
  if (plan.stamp_ns > now_ns + skew || plan.stamp_ns < now_ns - skew) return PlanRefusal::Stamp;
  return PlanRefusal::None;
}

PlanRefusal PlanFollower::receive(const messages::Plan& plan, std::uint64_t current_cycle,
                                  std::int64_t now_ns) {
  if (plan.vehicle_id != vehicle_)
    throw std::invalid_argument("plan follower of vehicle " + std::to_string(vehicle_) +
                                " given the plan of vehicle " + std::to_string(plan.vehicle_id));
  const PlanRefusal refusal = check(plan, current_cycle, now_ns);
  switch (refusal) {
    case PlanRefusal::None: break;
    case PlanRefusal::Shape: ++counters_.refused_shape; return refusal;
    case PlanRefusal::OutOfBounds: ++counters_.refused_out_of_bounds; return refusal;
    case PlanRefusal::Cycle: ++counters_.refused_cycle; return refusal;
    case PlanRefusal::Stamp: ++counters_.refused_stamp; return refusal;
  }
  if (contingency_.has_plan() && plan.cycle < contingency_.plan().cycle)
    return PlanRefusal::None;  // older than the one held
  if (plan.status != messages::PlanStatus::Solved) ++counters_.fallback_plans;
  contingency_.follow(plan);
  return PlanRefusal::None;
}

}  // namespace gpgstack::perception
