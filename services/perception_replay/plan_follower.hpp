#pragma once
// The vehicle controller of a simulated autonomous car: applies the first input of
// the plan its planner published for this cycle; with no plan for this cycle it
// goes on with the plan it holds by the car's one contingency rule
// (car::Contingency: that plan's stages while fallback_stages have not gone, then
// braking along its path, the contingency the plan check held every plan to; the
// safe stop without a plan). Every applied input is counted by how it was chosen.
//
// It applies nothing the car could not do or the planner could not have meant
// now: a plan whose shape is not the game's (horizon, step), whose inputs lie
// outside the car's bounds, whose cycle is in the future (beyond the next cycle:
// the planner's state-timeout safe stop is for the next) or older than the
// shifted plan could still cover, or whose stamp is off this clock, is refused
// and counted by reason; the car goes on with the plan it holds. (One forged plan
// with cycle 10^12 would otherwise outrank every real plan for the rest of the
// run, and one with a = 1e300 would be applied.)
#include "gpgstack/car/contingency.hpp"
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/plan.hpp"

#include <Eigen/Core>

#include <chrono>
#include <cstdint>

namespace gpgstack::perception {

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

struct FollowerCounters : car::ControlCounts {  ///< the inputs applied, by where from
  std::uint64_t fallback_plans = 0;             ///< received plans marked shifted or safe stop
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
  bool has_plan_for(std::uint64_t cycle) const {
    return contingency_.has_plan() && contingency_.plan().cycle == cycle;
  }
  /// The input to apply over step `cycle`, from state x (car::Contingency::input).
  Eigen::Vector2d input(std::uint64_t cycle, const Eigen::Vector4d& x) {
    return contingency_.input(cycle, x);
  }
  car::PlanOutcome last_source() const { return contingency_.last_source(); }
  FollowerCounters counters() const;

 private:
  PlanRefusal check(const messages::Plan& plan, std::uint64_t current_cycle,
                    std::int64_t now_ns) const;

  const game::GameDefinition& def_;
  int vehicle_;
  PlanFollowerOptions options_;
  car::Contingency contingency_;  // the plan held, and what comes of it
  FollowerCounters counters_;     // refusals and fallback plans (applied: contingency_'s)
};

}  // namespace gpgstack::perception
