#pragma once
// What a car does without a fresh plan, in one place: the plan it follows (the
// plan history, in message form) and the rule that says what comes of it.
//
// The rule (GameDefinition::fallback_stages, F):
// - a plan is followed stage by stage while fewer than F stages have gone since it
//   was solved (stages_to_apply; a plan shifted k times has F − k left);
// - then the car brakes along the plan's path (planning::PathStop), the
//   contingency every plan is checked for (planning::PlanChecker's braking tail);
// - a safe-stop plan is braking from its first stage; with no plan at all the car
//   brakes as the safe stop does (planning::safe_stop_input).
//
// Its three users apply that one rule to the one history:
// - the planner (Car) publishes the followed plan shifted to a cycle it has no new
//   plan for (shifted) and checks a refused plan's fallback by rolling the rule
//   out (rollout);
// - the car's controller (perception's PlanFollower) applies it step by step
//   (input);
// - so what the planner checked, what it published and what the car did are one.
//
//   Contingency c(def, vehicle);
//   c.follow(plan);                          // the plan just published or received
//   messages::Plan& p = c.shifted(cycle, stamp, x);  // no new plan for `cycle`
//   Eigen::Vector2d u = c.input(cycle, x);   // what the car applies over the step
#include "gpgstack/car/plan_outcome.hpp"
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/planning/path_stop.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace gpgstack::car {

/// Shifts `plan` by one step in place: stage k+1 becomes stage k; the padded last
/// stage has zero input and every prediction's padded state is the last one moved
/// on at constant velocity; status FallbackShifted, fallback_age + 1. Does not
/// allocate. Throws std::invalid_argument for a plan whose sizes do not match its
/// horizon.
void shift_plan(messages::Plan& plan);

/// How many of a plan's stages, from its cycle on, a car applies before it brakes:
/// a safe stop's all of them (they brake); any other's fallback_stages (at most its
/// horizon) less the shifts it has had.
int stages_to_apply(const messages::Plan& plan, int fallback_stages);

/// Whether a plan still has a stage a car applies before braking and is not a
/// safe stop: whether shifting it on is following a solved plan.
bool has_solved_stage(const messages::Plan& plan, int fallback_stages);

/// The steps from cycle `last` to `cycle`: 1 when `cycle` is not later or there is
/// no `last`, at most 2^20. The one count of "steps since": a plan's age, a warm
/// start's.
int steps_since(const std::optional<std::uint64_t>& last, std::uint64_t cycle);

/// What a car applied over a step, counted by where it came from.
struct ControlCounts {
  /// A plan's first stage (from_plan), a later stage of the plan followed
  /// (from_shifted_plan), braking (safe_stops).
  std::uint64_t from_plan = 0, from_shifted_plan = 0, safe_stops = 0;
  /// Of from_plan, the first stages of plans the planner marked as its fallback
  /// (shifted or safe stop): inputs from a fallback, though applied as published.
  std::uint64_t from_fallback_plan = 0;
  /// Adds another car's (the totals over every car).
  ControlCounts& operator+=(const ControlCounts& o);
};

class Contingency {
 public:
  /// `vehicle` indexes def.vehicles. Throws std::invalid_argument for one the game
  /// does not have. Reserves every plan's storage: nothing allocates once the
  /// first plan of the game's size has been followed.
  Contingency(const game::GameDefinition& def, int vehicle, planning::SafeStopOptions options = {});

  int vehicle() const { return vehicle_; }
  int fallback_stages() const { return def_.fallback_stages; }

  // --- The history ---------------------------------------------------------
  /// From now on the car follows `plan` (its own vehicle's: the caller checked
  /// it). Copies it into reused storage (one per kind, braking or not: a switch
  /// between them allocates nothing once both have been followed).
  void follow(const messages::Plan& plan);
  /// A new run began (perception restarted): nothing is left to follow.
  void forget() { has_plan_ = false; }
  bool has_plan() const { return has_plan_; }
  /// The plan followed (valid when has_plan()).
  const messages::Plan& plan() const { return stop_followed_ ? followed_stop_ : followed_plan_; }
  /// Stamps the plan followed with when it was sent (the planner publishes it).
  void stamp_sent(std::int64_t stamp_ns) { followed().stamp_ns = stamp_ns; }
  /// Steps from the followed plan's cycle to `cycle`: 1 when it is not later (or
  /// there is no plan), at most 2^20.
  int steps_to(std::uint64_t cycle) const;
  /// Whether the followed plan, shifted to `cycle`, still has a solved stage to
  /// apply (has_solved_stage): there is a plan to shift on, not only braking.
  bool can_shift_to(std::uint64_t cycle) const;

  // --- The planner's side: a plan for a cycle without a new solved plan --------
  /// The followed plan shifted to `cycle`, answering the world state stamped
  /// `world_stamp_ns`: by steps_to(cycle) steps while it has stages to apply; once
  /// they are used up, braking along its path from the measured state (from the
  /// state it predicts for now, without one); after a safe stop, a safe stop from
  /// the measured state. Before any plan: a safe stop from the measured state.
  /// Returns storage reused from call to call (the caller stamps and publishes it
  /// in place; it is not followed until follow()). Throws std::logic_error with
  /// neither a plan nor a measured state.
  messages::Plan& shifted(std::uint64_t cycle, std::int64_t world_stamp_ns,
                          const std::optional<Eigen::Vector4d>& measured);
  /// A safe stop for `cycle` from the measured state: braking now.
  messages::Plan& stop_from(std::uint64_t cycle, std::int64_t world_stamp_ns,
                            const Eigen::Vector4d& measured);
  /// A safe stop for `cycle` from the state the followed plan predicts for it,
  /// whatever stages it has left: without a world state the planner cannot know
  /// that its plan still fits. Throws std::logic_error without a plan.
  messages::Plan& stop_where_predicted(std::uint64_t cycle, std::int64_t world_stamp_ns);

  /// What the car applies over the horizon from x0 if `plan` (its own vehicle's)
  /// is the last plan it gets: its stages to apply, then braking along its path,
  /// into `inputs` (horizon × 2, stage-major; nothing allocates once it has its
  /// size). The rule input() applies step by step, rolled out for a check.
  void rollout(const messages::Plan& plan, const Eigen::Vector4d& x0, std::vector<double>& inputs);

  // --- The car's side: the controller ---------------------------------------
  /// The input to apply over step `cycle` from state x: the followed plan's stage
  /// for `cycle`, braking along its path once its stages are used up (planned once,
  /// from the state where the braking begins), the safe stop's input without a
  /// plan for it. Counted in counts().
  Eigen::Vector2d input(std::uint64_t cycle, const Eigen::Vector4d& x);
  /// Where the last input() came from.
  PlanOutcome last_source() const { return last_; }
  const ControlCounts& counts() const { return counts_; }

 private:
  /// Fills stop_out_ with a safe stop from x0, aged from the followed plan by `steps`.
  messages::Plan& safe_stop_from(const Eigen::Vector4d& x0, std::uint64_t steps);
  static messages::Plan& stamped(messages::Plan& out, int vehicle, std::uint64_t cycle,
                                 std::int64_t world_stamp_ns);

  const game::GameDefinition& def_;
  int vehicle_;
  planning::SafeStopOptions options_;
  // Storage by kind: plans with every vehicle's prediction (solved, shifted) and
  // braking plans with the car's own, so that no switch between them reallocates.
  messages::Plan followed_plan_, followed_stop_;
  bool stop_followed_ = false;  // which of them is followed (an index: copies stay whole)
  messages::Plan& followed() { return stop_followed_ ? followed_stop_ : followed_plan_; }
  messages::Plan shift_out_, stop_out_;  // what shifted() and the stops return
  bool has_plan_ = false;
  planning::PathStop path_stop_;
  /// The controller's braking along plan_'s path, from the state where it began.
  std::vector<double> braking_inputs_, braking_states_;
  bool braking_ = false;                           // braking_inputs_ are plan_'s
  std::vector<double> tail_inputs_, tail_states_;  // rollout()'s braking
  PlanOutcome last_ = PlanOutcome::Applied;
  ControlCounts counts_;
};

}  // namespace gpgstack::car
