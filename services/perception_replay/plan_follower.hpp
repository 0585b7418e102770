#pragma once
// The vehicle controller of a simulated autonomous car: applies the first input of
// the plan its planner published for this cycle; with no plan for this cycle it
// applies the last plan's input for this cycle (the plan shifted, as a real
// controller holds on to its last trajectory) for up to fallback_stages stages
// (GameDefinition), and after that, or when there was never a plan, it brakes (a
// safe stop): the contingency the plan check held every plan to. Every applied
// input is counted by how it was chosen.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/plan.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>

namespace gpgstack::perception {

enum class AppliedFrom { Plan, ShiftedPlan, SafeStop };

struct FollowerCounters {
  std::uint64_t from_plan = 0, from_shifted_plan = 0, safe_stops = 0;
  std::uint64_t fallback_plans = 0;  ///< received plans marked shifted or safe stop
};

/// Every follower's counters added up.
struct FollowerTotals {
  std::uint64_t from_plan = 0, from_shifted_plan = 0, safe_stops = 0, fallback_plans = 0;
};

class PlanFollower {
 public:
  PlanFollower(const game::GameDefinition& def, int vehicle);
  int vehicle() const { return vehicle_; }
  /// Takes a plan of this vehicle (others are the caller's mistake: std::invalid_argument).
  void receive(const messages::Plan& plan);
  /// Whether the plan held answers `cycle`.
  bool has_plan_for(std::uint64_t cycle) const { return plan_ && plan_->cycle == cycle; }
  /// The input to apply over step `cycle`, from state x (for a safe stop).
  Eigen::Vector2d input(std::uint64_t cycle, const Eigen::Vector4d& x);
  AppliedFrom last_source() const { return last_; }
  const FollowerCounters& counters() const { return counters_; }

 private:
  const game::GameDefinition& def_;
  int vehicle_;
  std::optional<messages::Plan> plan_;
  AppliedFrom last_ = AppliedFrom::Plan;
  FollowerCounters counters_;
};

}  // namespace gpgstack::perception
