#pragma once
// The vehicle controller of a simulated autonomous car: applies the first input of
// the plan its planner published for this cycle; with no plan for this cycle it
// applies the last plan's input for this cycle (the plan shifted, as a real
// controller holds on to its last trajectory) for up to fallback_stages stages
// (GameDefinition), and after that it brakes along that plan's path
// (planning::PathStop): the contingency the plan check held every plan to. When
// there was never a plan, or past a safe-stop plan, it brakes as the safe stop
// does. Every applied input is counted by how it was chosen.
//
// It applies nothing the car could not do or the planner could not have meant
// now: a plan whose shape is not the game's (horizon, step), whose inputs lie
// outside the car's bounds, whose cycle is in the future (beyond the next cycle:
// the planner's state-timeout safe stop is for the next) or older than the
// shifted plan could still cover, or whose stamp is off this clock, is refused
// and counted by reason; the car goes on with the plan it holds. (One forged plan
// with cycle 10^12 would otherwise outrank every real plan for the rest of the
// run, and one with a = 1e300 would be applied.)
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/planning/path_stop.hpp"

#include <Eigen/Core>

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace gpgstack::perception {

enum class AppliedFrom { Plan, ShiftedPlan, SafeStop };

/// Why a plan was not taken (None: it was).
enum class PlanRefusal { None, Shape, OutOfBounds, Cycle, Stamp };
const char* to_string(PlanRefusal r);

struct PlanFollowerOptions {
  /// How far an input may lie outside the car's bounds (the solver's projections
  /// are exact; this only absorbs a round trip through text or another language).
  double input_tolerance = 1e-6;
  /// How far a plan's stamp may be from this clock, either way. 1 s: five cycles,
  /// far beyond a plan's publish latency, far below a replayed or forged one.
  std::chrono::nanoseconds max_stamp_skew = std::chrono::seconds(1);
};

struct FollowerCounters {
  /// Inputs applied: a received plan's first stage (from_plan), a later stage of
  /// the plan held (from_shifted_plan), braking (safe_stops).
  std::uint64_t from_plan = 0, from_shifted_plan = 0, safe_stops = 0;
  /// Of from_plan, the first stages of plans the planner marked as its fallback
  /// (shifted or safe stop): inputs from a fallback, though applied as published.
  std::uint64_t from_fallback_plan = 0;
  std::uint64_t fallback_plans = 0;  ///< received plans marked shifted or safe stop
  /// Refused plans, by reason.
  std::uint64_t refused_shape = 0, refused_out_of_bounds = 0, refused_cycle = 0, refused_stamp = 0;
  std::uint64_t refused() const {
    return refused_shape + refused_out_of_bounds + refused_cycle + refused_stamp;
  }
  /// Adds another follower's (the totals over every car).
  FollowerCounters& operator+=(const FollowerCounters& o);
};

class PlanFollower {
 public:
  PlanFollower(const game::GameDefinition& def, int vehicle, PlanFollowerOptions options = {});
  int vehicle() const { return vehicle_; }
  /// Takes a plan of this vehicle (others are the caller's mistake:
  /// std::invalid_argument), received while the world is at `current_cycle`, at
  /// `now_ns` of the stamp clock. Returns why it was refused, or None.
  PlanRefusal receive(const messages::Plan& plan, std::uint64_t current_cycle, std::int64_t now_ns);
  /// Whether the plan held answers `cycle`.
  bool has_plan_for(std::uint64_t cycle) const { return plan_ && plan_->cycle == cycle; }
  /// The input to apply over step `cycle`, from state x (for a safe stop).
  Eigen::Vector2d input(std::uint64_t cycle, const Eigen::Vector4d& x);
  AppliedFrom last_source() const { return last_; }
  const FollowerCounters& counters() const { return counters_; }

 private:
  PlanRefusal check(const messages::Plan& plan, std::uint64_t current_cycle,
                    std::int64_t now_ns) const;

  const game::GameDefinition& def_;
  int vehicle_;
  PlanFollowerOptions options_;
  std::optional<messages::Plan> plan_;
  /// The braking along plan_'s path, from the state where it began.
  planning::PathStop path_stop_;
  std::vector<double> braking_inputs_, braking_states_;
  bool braking_ = false;  // braking_inputs_ are plan_'s
  AppliedFrom last_ = AppliedFrom::Plan;
  FollowerCounters counters_;
};

}  // namespace gpgstack::perception
