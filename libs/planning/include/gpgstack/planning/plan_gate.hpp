#pragma once
// Whether an autonomous car applies the plan its solver just returned. A plan is
// applied only when the solver converged or stopped on a limit (iterations, time,
// evaluations) AND the independent check (PlanChecker) finds every pair at least
// the margin apart along it, and along its contingency: its first
// fallback_stages stages, then braking along its path (the braking tail, PathStop).
// Otherwise the car falls back: to its last applied plan, shifted by the steps
// since it was applied (braking along its path once fallback_stages have gone), or
// to braking now (safe_stop_plan).
// Both are checked against the other vehicles' motion as the new solve predicts
// it: the shifted plan is used if it passes, else braking if that passes, else
// whichever keeps the pairs farther apart; once the last plan is fallback_stages
// old, braking, and after braking there is nothing to shift until a new plan
// passes. Each fallback is counted.
//
//   PlanGate gate(definition, vehicle, {.check = {.margin = 0.3}});
//   planner.plan(states);
//   const PlanGateDecision& d = gate.decide(planner, states);
//   apply(d.input);  // d.outcome: Applied, Shifted or SafeStop
#include "gpgstack/names/name_table.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/planning/path_stop.hpp"
#include "gpgstack/planning/plan_checker.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace gpgstack::planning {

enum class PlanOutcome {
  Applied,   ///< the new plan passed
  Shifted,   ///< the last applied plan, shifted: the new one failed
  SafeStop,  ///< braking: the new plan failed and the last applied one is used up
};

inline constexpr names::NameTable kPlanOutcomeNames{
    std::pair{PlanOutcome::Applied, std::string_view("applied")},
    std::pair{PlanOutcome::Shifted, std::string_view("shifted")},
    std::pair{PlanOutcome::SafeStop, std::string_view("safe_stop")}};

struct PlanGateOptions {
  /// The independent check; its margin is what the plans are held to.
  PlanCheckOptions check;
  SafeStopOptions safe_stop;
};

struct PlanGateDecision {
  PlanOutcome outcome = PlanOutcome::Applied;
  Eigen::Vector2d input = Eigen::Vector2d::Zero();  ///< what the vehicle applies now
  int fallback_age = 0;            ///< steps since the applied plan was solved (0: the new one)
  bool status_acceptable = false;  ///< converged or stopped on a limit
  PlanCheckResult check;           ///< of the new plan (when its status was acceptable)
};

struct PlanGateCounts {
  int applied = 0, shifted = 0, safe_stops = 0;
  int failed_status = 0;  ///< new plans refused for their solver status
  int failed_check = 0;   ///< new plans refused by the independent check
};

/// Whether a game's plans are gated by default: with the exact collision models
/// (which hold a margin the check can hold them to), not with the paper's product
/// form (whose plans keep no margin; its table applies every plan).
bool checks_plans_by_default(const game::GameDefinition& def);

/// The margin the independent check holds a game's plans to: the exact model's
/// margin; 0 (no overlap) for the product form, which promises no more.
double plan_check_margin(const game::GameDefinition& def);

/// The gate's options for a game: the check at plan_check_margin, the rest default.
PlanGateOptions default_gate_options(const game::GameDefinition& def);

/// Why a plan was refused, for logs: the solver status, or the pair, distance and
/// time the check found.
std::string describe_refusal(const game::GameDefinition& def, const PlanGateDecision& decision,
                             solver::SolverStatus status, double margin);

class PlanGate {
 public:
  /// `vehicle` indexes definition.vehicles and must be a player. Throws
  /// std::invalid_argument otherwise, or for bad check options.
  PlanGate(const game::GameDefinition& definition, int vehicle, PlanGateOptions options = {});

  /// After planner.plan(states): decides and returns what the vehicle applies.
  /// `steps`: the steps since the last decision (more than 1 when states were
  /// not planned from: lost or skipped), by which the applied plan has aged.
  /// Allocates nothing after the first call. Throws std::invalid_argument for
  /// steps below 1.
  const PlanGateDecision& decide(GpgPlanner& planner, const std::vector<Eigen::Vector4d>& states,
                                 int steps = 1);
  /// The car was told to brake by other means (the planner's safe stop when no
  /// world state came): there is no applied plan left to shift.
  void forget_applied();

  const PlanGateCounts& counts() const { return counts_; }
  const PlanGateOptions& options() const { return options_; }

 private:
  const game::GameDefinition& def_;
  int vehicle_;
  int input_size_;
  PlanGateOptions options_;
  PlanChecker checker_;
  /// Fills shifted_inputs_ from the measured state x0: the applied plan from its
  /// stage age_ for `stages` stages, then braking along its path.
  void braking_after(const Eigen::Vector4d& x0, int stages);

  std::vector<double> applied_inputs_;  // the last applied plan's inputs, stage-major
  std::vector<double> applied_states_;  // and the vehicle's states along it
  PathStop path_stop_;
  std::vector<double> shifted_inputs_;             // its shifted candidate, stage-major
  std::vector<double> tail_inputs_, tail_states_;  // the candidate's safe stop
  bool has_applied_ = false;
  int age_ = 0;  // steps since applied_inputs_ was solved
  std::vector<double> stop_inputs_, stop_states_;
  solver::Vec candidate_;  // a fallback's decision vector, for its check
  PlanGateDecision decision_;
  PlanGateCounts counts_;
};

}  // namespace gpgstack::planning
