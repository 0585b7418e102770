#pragma once
// The closed loop of the paper's experiment, for any number of humans and
// autonomous cars: the world (TrafficSimulation: its humans solve their own games
// with everyone's true parameters) plus one car::Car per autonomous car, which
// plans with its own beliefs from the measured states and applies what it
// decides (the new plan, its contingency's shifted plan, or braking); each
// autonomous car's learner (if any) updates its belief of the humans, and the
// world moves one step.
#include "gpgstack/car/car.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/metrics.hpp"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gpgstack::simulation {

/// What a run is: the humans' true behaviour, the autonomous cars' initial belief
/// of it, and whether that belief is learned online. An empty behaviour name means
/// the file's parameters (for a scene without humans).
struct RunCase {
  std::string human_behaviour = "courteous";
  std::string belief = "courteous";
  bool learning = false;
  std::string label() const;
};

/// Updates an autonomous car's belief θ̂ after a step from what it observed.
class BeliefLearner {
 public:
  virtual ~BeliefLearner() = default;
  struct Observation {
    const std::vector<Eigen::Vector4d>* states;   ///< x_t of all vehicles
    const std::vector<Eigen::Vector2d>* applied;  ///< u_t of all vehicles
    planning::GpgPlanner* planner;                ///< the car's planner, solved at t
  };
  /// Returns the new θ̂ (full parameter vector) and the time it took [s].
  virtual std::vector<double> update(const Observation& observation, double& seconds) = 0;
  /// The solver stats of the last update, if the learner solves a problem.
  virtual const solver::AlmStats* last_stats() const { return nullptr; }
};

struct StepRecord {
  int step = 0;
  std::vector<Eigen::Vector4d> states;  ///< x_t
  std::vector<Eigen::Vector2d> inputs;  ///< u_t
  StepMetrics metrics;
  /// Each autonomous car's θ̂ used at t (RunResult::autonomous_players order).
  std::vector<std::vector<double>> beliefs;
  std::vector<solver::AlmStats> solves;  ///< per GPG vehicle, in players order
  std::vector<double> solve_seconds;     ///< wall time per GPG vehicle
  /// Per autonomous car, its learner's update at t (learning runs; else empty).
  std::vector<double> learning_seconds;
  std::vector<solver::AlmStats> learning_stats;
  /// Per GPG vehicle: what it applied (humans always apply their plan).
  std::vector<car::PlanOutcome> outcomes;
  /// Predicted states of every vehicle in each GPG vehicle's plan: [player][vehicle][k].
  std::vector<std::vector<std::vector<Eigen::Vector4d>>> plans;
};

struct RunResult {
  RunCase run;
  /// The autonomous cars, as indices into the game's players.
  std::vector<int> autonomous_players;
  std::vector<StepRecord> steps;
  double potential_shared_per_player = 0.0;  ///< Σ_t of the per-step values
  double potential_shared_once = 0.0;
  double max_violation = 0.0;
  /// Smallest distance between two vehicles over the run, at the steps and
  /// between them (StepMetrics::min_distance), and the pair and step where.
  double min_distance = 0.0;
  std::array<int, 2> closest_pair{-1, -1};
  int closest_step = -1;
  /// The autonomous cars' decisions (with PlanAcceptance::Checked), players order;
  /// zero counts for the others.
  std::vector<car::CarCounts> gate_counts;
};

struct ClosedLoopOptions {
  planning::GpgPlannerOptions planner;
  /// Record every vehicle's predicted trajectory of every plan (for pictures).
  bool record_plans = false;
  /// Which plans the autonomous cars apply; empty: car::default_acceptance.
  std::optional<car::PlanAcceptance> acceptance;
  /// Sub-steps per step at which the run's minimum distance is measured.
  int distance_substeps = 8;
  /// Called after every step (progress reporting); may be empty.
  std::function<void(const StepRecord&)> on_step;
};

/// The scenario with both its solvers (the GPG's and the learner's) run in `mode`
/// (solver::with_limit_mode): Deterministic drops every wall-clock cap, so a run
/// gives the same trajectory however fast or loaded the machine; Realtime keeps
/// the file's caps.
scenario::Scenario with_limit_mode(scenario::Scenario scenario, solver::LimitMode mode);

/// Runs scenario.steps steps. Every autonomous car plans its own game with its own
/// belief; in a learning run `learners` holds one learner per autonomous car (in
/// players order), each updating its car's belief. Throws std::invalid_argument
/// for a behaviour the scenario does not define or a learner count that does not
/// match.
RunResult run_closed_loop(const scenario::Scenario& scenario, const RunCase& run,
                          const ClosedLoopOptions& options,
                          const std::vector<BeliefLearner*>& learners);

}  // namespace gpgstack::simulation
