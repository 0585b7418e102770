#pragma once
// An autonomous car's planning: its GPG planner, the independent check of every
// plan it would apply, and its Contingency (the plan it follows and what comes of
// it). The simulated car of the one-process closed loop and the planner service
// both plan through this class, so what a car applies, publishes and falls back
// to is decided in one place.
//
// A plan is applied by its PlanAcceptance: every plan (the paper's protocol), a
// converged one, or (Checked, the default with the exact collision model) one that
// converged or stopped on a limit AND passes planning::PlanChecker at the model's
// margin along it and along its contingency (its first fallback_stages stages,
// then braking along its path). A refused plan falls back: to the plan followed so
// far shifted on, or to braking now (a safe stop). Under Checked both are checked
// against the other vehicles' motion as the new solve predicts it: the shifted
// plan is used if it passes, else braking if that passes, else whichever keeps the
// pairs farther apart; once the followed plan has no stage left to shift, braking.
//
// Two halves, for the planner service's two threads: solve() may run on a solve
// thread while the car's own thread calls decide(), fall_back() or
// stop_without_state() for an earlier cycle; they touch disjoint state.
//
//   Car car(def, vehicle, theta, planner_options, default_car_options(def));
//   const SolvedPlan& solved = car.solve(states, cycle, stamp);
//   const CarDecision& d = car.decide(solved);
//   publish(*d.plan);  apply(d.input);  // d.outcome: Applied, Shifted or SafeStop
#include "gpgstack/car/contingency.hpp"
#include "gpgstack/car/plan_outcome.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/names/name_table.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/planning/plan_checker.hpp"
#include "gpgstack/planning/safe_stop.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gpgstack::car {

/// Which plans a car applies.
enum class PlanAcceptance {
  /// Every finite plan, whatever the solver's status: the paper's protocol, which
  /// its table reproduces (the default with the paper's product-form model).
  Always,
  /// Finite plans whose solve converged: a car on a deadline with the product
  /// form (it promises no margin to check plans against).
  Converged,
  /// Plans that converged or stopped on a limit and pass the independent check at
  /// the collision model's margin. The default with the exact model.
  Checked,
};

inline constexpr names::NameTable kPlanAcceptanceNames{
    std::pair{PlanAcceptance::Always, std::string_view("always")},
    std::pair{PlanAcceptance::Converged, std::string_view("converged")},
    std::pair{PlanAcceptance::Checked, std::string_view("checked")}};

/// Checked with the exact collision models (which hold a margin the check can
/// hold plans to), Always with the paper's product form (its plans keep no
/// margin; its table applies every plan).
PlanAcceptance default_acceptance(const game::GameDefinition& def);

/// The margin the independent check holds a game's plans to: the exact model's
/// margin; 0 (no overlap) for the product form, which promises no more.
double plan_check_margin(const game::GameDefinition& def);

struct CarOptions {
  PlanAcceptance acceptance = PlanAcceptance::Checked;
  /// The independent check (Checked); its margin is what the plans are held to.
  planning::PlanCheckOptions check;
  /// How the car brakes (the contingency and the safe stop).
  planning::SafeStopOptions safe_stop;
};

/// The options for a game: default_acceptance, the check at plan_check_margin,
/// the rest default.
CarOptions default_car_options(const game::GameDefinition& def);

/// A solve's plan and what decide() needs of it, copied out of the planner (it is
/// handed from the solve thread to the car's thread).
struct SolvedPlan {
  /// The car's plan: status Solved, fallback age 0, the cycle and world stamp it
  /// answers, every vehicle's prediction (the caller may annotate them).
  messages::Plan plan;
  solver::AlmStats stats;
  std::vector<Eigen::Vector4d> states;  ///< the measured states it was solved from
  solver::Vec x;                        ///< the game's decision vector
  std::vector<Eigen::Vector2d> held;    ///< the inputs the non-players hold
  bool finite = false;                  ///< x and every prediction are finite
  bool status_acceptable = false;       ///< converged or stopped on a limit
  /// The independent check of the plan (Checked acceptance, finite and acceptable).
  std::optional<planning::PlanCheckResult> check;
};

/// What the car follows from this cycle on.
struct CarDecision {
  PlanOutcome outcome = PlanOutcome::Applied;
  /// The plan now followed (the contingency's): the solved plan, the followed one
  /// shifted on, or a safe stop. Valid until the car's next decision.
  const messages::Plan* plan = nullptr;
  Eigen::Vector2d input = Eigen::Vector2d::Zero();  ///< its first stage: applied now
  /// Why the solved plan was refused (outcome not Applied).
  enum class Refusal { None, NotFinite, Status, Check } refusal = Refusal::None;
};

/// Every decision, counted.
struct CarCounts {
  int applied = 0, shifted = 0, safe_stops = 0;
  int failed_status = 0;  ///< solved plans refused for their solver status
  int failed_check = 0;   ///< solved plans refused by the independent check
  int not_finite = 0;     ///< solved plans with a non-finite input or state
  CarCounts& operator+=(const CarCounts& o);
};

class Car {
 public:
  /// `vehicle` indexes definition.vehicles and must be a player. Throws
  /// std::invalid_argument otherwise, or for bad check options.
  Car(const game::GameDefinition& definition, int vehicle, std::vector<double> theta,
      planning::GpgPlannerOptions planner, CarOptions options);
  // Its checkers and contingency refer to its planner's game: it stays in place.
  Car(const Car&) = delete;
  Car& operator=(const Car&) = delete;

  int vehicle() const { return vehicle_; }
  const game::GameDefinition& definition() const { return planner_.definition(); }
  const CarOptions& options() const { return options_; }
  /// The car's planner (the solve thread's): its beliefs, solver options, solution.
  planning::GpgPlanner& planner() { return planner_; }
  const planning::GpgPlanner& planner() const { return planner_; }

  /// Solves the game from the measured states for `cycle` (warm-started from the
  /// last solve shifted by the cycles since), fills the plan answering the world
  /// state stamped `world_stamp_ns`, and checks it (Checked acceptance). Allocates
  /// nothing after the first call. Throws std::invalid_argument for states that
  /// are not the game's.
  SolvedPlan& solve(const std::vector<Eigen::Vector4d>& states, std::uint64_t cycle,
                    std::int64_t world_stamp_ns);
  /// What the car follows from `solved` (this car's, of a cycle after the plan it
  /// follows): the solved plan if its acceptance takes it, else the fallback
  /// (above). Allocates nothing after the first call.
  const CarDecision& decide(const SolvedPlan& solved);
  /// No solved plan for `cycle` in time (a missed deadline): the contingency's
  /// shifted plan (Contingency::shifted), now followed.
  const messages::Plan& fall_back(std::uint64_t cycle, std::int64_t world_stamp_ns,
                                  const std::optional<Eigen::Vector4d>& measured);
  /// No world state for `cycle` in time: a safe stop from where the followed plan
  /// predicts the car, now followed. Throws std::logic_error before any plan.
  const messages::Plan& stop_without_state(std::uint64_t cycle, std::int64_t world_stamp_ns);
  /// A new run began (perception restarted): nothing is left to follow or shift.
  void new_run() { contingency_.forget(); }
  /// The plan followed was sent at `stamp_ns` (the planner publishes it as is).
  void stamp_sent(std::int64_t stamp_ns) { contingency_.stamp_sent(stamp_ns); }

  const Contingency& contingency() const { return contingency_; }
  const CarCounts& counts() const { return counts_; }

  /// Why `decision` refused `solved`, for logs: the solver status, or the pair,
  /// distance and time the check found. Empty for an applied plan.
  std::string describe_refusal(const CarDecision& decision, const SolvedPlan& solved) const;

 private:
  /// Whether the acceptance takes the solved plan; sets decision_.refusal.
  bool accepts(const SolvedPlan& solved);
  /// The Checked fallback of a refused finite plan: whether the car keeps to
  /// `shifted` (the followed plan shifted to this cycle; nullptr when nothing is
  /// left to shift), checked with its contingency, rather than braking now.
  bool keeps_shifted(const SolvedPlan& solved, const messages::Plan* shifted);
  const CarDecision& decided(PlanOutcome outcome, const messages::Plan& plan);

  planning::GpgPlanner planner_;
  const game::GameLayout* layout_;  // the planner's, fixed at construction: both threads read it
  int vehicle_;
  CarOptions options_;
  // The solve thread's.
  planning::PlanChecker solve_checker_;
  SolvedPlan solved_;
  std::optional<std::uint64_t> last_cycle_;  // of the last solve: its warm start's age
  // The car's thread's.
  planning::PlanChecker fallback_checker_;
  Contingency contingency_;
  std::vector<double> rollout_, stop_inputs_, stop_states_;
  solver::Vec candidate_;  // a fallback's decision vector, for its check
  CarDecision decision_;
  CarCounts counts_;
};

}  // namespace gpgstack::car
