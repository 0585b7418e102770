#pragma once
// The planner service's work without its I/O: from a world state message and the
// car's current beliefs, solve the car's GPG and produce the plan message; apply
// the learner's estimates; and keep what the deadline logic falls back to (the
// last plan, shifted, then a safe stop). PlannerNode wires it to DDS; tests drive
// it directly.
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/world_state.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/planning/plan_gate.hpp"
#include "gpgstack/planning/safe_stop.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/parameter_composer.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace gpgstack::planner {

/// Why a solve's plan may not be published.
struct SolveOutcome {
  bool usable = false;
  std::string reason;  ///< empty when usable
  solver::AlmStats stats;
  /// The plan gate refused the plan (a game with the exact collision model): a
  /// fallback is published in every limit mode, the one `fallback` says.
  bool refused = false;
  planning::PlanOutcome fallback = planning::PlanOutcome::Applied;
};

class PlannerCore {
 public:
  /// Plans for `vehicle` (an autonomous player) believing `belief` of the humans
  /// and, of the other autonomous cars while they share nothing, their behaviour
  /// `unshared_belief` where they define it (empty: the scenario's values).
  /// `limits` Deterministic drops the scenario's wall-clock caps.
  PlannerCore(const scenario::Scenario& scenario, int vehicle, const std::string& belief,
              solver::LimitMode limits, const std::string& unshared_belief = {},
              std::int64_t loaded_ns = 0);

  int vehicle() const { return vehicle_; }
  const game::GameDefinition& definition() const { return planner_.definition(); }
  const std::vector<double>& parameters() const { return planner_.parameters(); }
  /// Where each player's parameters come from (sharing::ParameterComposer).
  const sharing::ParameterComposer& beliefs() const { return composer_; }

  /// Writes the estimates into the beliefs. Throws std::invalid_argument naming the
  /// problem (unknown vehicle, wrong sizes, not finite, this car's own); the
  /// beliefs are then kept.
  void apply_estimates(const messages::ParameterEstimates& estimates);
  /// The other cars' shared values valid now, `valid[0 .. count)`.
  void set_shared(const std::vector<messages::VehicleParameters>& valid, std::size_t count);
  /// Changes this car's own parameter θ[index] (a parameter of the car): what it
  /// shares from now on. Throws std::invalid_argument for another car's index.
  void set_own_parameter(int index, double value);

  /// Solves from `world` with at most `budget` of wall time (nothing: the limit
  /// mode's caps only) and fills plan() for it (status Solved, fallback age 0,
  /// cycle and world stamp of `world`; the publish stamp is the caller's). The
  /// outcome is not usable when the solve did not converge or produced anything
  /// non-finite, and, with the exact collision model, when the plan gate refuses
  /// it (planning::PlanGate: the independent check at the model's margin). Throws std::invalid_argument for a world state that is not the
  /// game's (unknown or missing vehicle, wrong role or size, NaN).
  const SolveOutcome& solve(const messages::WorldState& world,
                            std::optional<std::chrono::nanoseconds> budget);
  /// The same from a world state already converted (conversions::from_world_state)
  /// of cycle `cycle`, stamped `world_stamp_ns`.
  const SolveOutcome& solve(const conversions::GameState& state, std::uint64_t cycle,
                            std::int64_t world_stamp_ns,
                            std::optional<std::chrono::nanoseconds> budget);
  /// The plan of the last solve.
  const messages::Plan& plan() const { return plan_; }
  /// What the car was sent is not the lineage of the gate's last applied plan (a
  /// safe stop when no world state came, a fallback when a solve missed its
  /// deadline, a new run): the gate has no applied plan left to shift, so that
  /// what it checks stays what the planner publishes.
  void forget_applied_plan();

 private:
  planning::GpgPlanner planner_;
  int vehicle_ = -1;
  sharing::ParameterComposer composer_;
  std::optional<planning::PlanGate> gate_;  // with the exact collision model
  solver::Seconds max_time_{0.0};           // the limit mode's cap
  messages::Plan plan_;
  SolveOutcome outcome_;
  conversions::GameState state_;
  /// The cycle of the previous solve: the warm start is shifted by the cycles since.
  std::optional<std::uint64_t> last_cycle_;
};

/// What the planner publishes when it has no new plan: the last published plan
/// shifted by one step per missed cycle until it is fallback_stages old (the
/// game's: as the car's controller does), then a safe stop from the measured state
/// or, without one, from the state its last plan predicted for now.
class PlanFallback {
 public:
  PlanFallback(const game::GameDefinition& def, int vehicle,
               planning::SafeStopOptions options = {});
  /// The plan just published (solved or not): the next fallback starts from it.
  void published(const messages::Plan& plan);
  bool has_plan() const { return has_plan_; }
  /// A new run began (perception restarted): the last plan is not shifted again.
  void forget() { has_plan_ = false; }
  /// The plan published last (valid when has_plan()).
  const messages::Plan& last() const { return last_; }
  /// The fallback for `cycle`, answering the world state stamped `world_stamp_ns`:
  /// shifted by (cycle − last cycle) steps; once its fallback_stages are used up,
  /// braking along its path from the measured state (what the car does without
  /// a plan, and what the plan was checked for); after a safe stop, a safe stop
  /// from the measured state. Returns its own
  /// storage (reused from cycle to cycle: the caller stamps and publishes it in
  /// place); throws std::logic_error before any plan was published and no state is
  /// known.
  messages::Plan& next(std::uint64_t cycle, std::int64_t world_stamp_ns,
                       const std::optional<Eigen::Vector4d>& measured_state);
  /// A safe stop for `cycle` from the state the last plan predicts for it, whatever
  /// stages it has left: without a world state the planner cannot know that its
  /// plan still fits. Throws std::logic_error before any plan was published.
  messages::Plan& stop(std::uint64_t cycle, std::int64_t world_stamp_ns);
  /// A safe stop for `cycle` from the measured state (the plan gate chose braking).
  messages::Plan& stop_from(std::uint64_t cycle, std::int64_t world_stamp_ns,
                            const Eigen::Vector4d& measured_state);

 private:
  const game::GameDefinition& def_;
  int vehicle_;
  planning::SafeStopOptions options_;
  /// Fills out_ with a safe stop from x0, aged from the last plan by `steps`.
  void safe_stop_from(const Eigen::Vector4d& x0, std::uint64_t steps);

  messages::Plan last_, out_;
  planning::PathStop path_stop_;
  bool has_plan_ = false;
};

}  // namespace gpgstack::planner
