#pragma once
// The world the planners of a scenario drive in, one step at a time: human drivers
// act as in run_closed_loop (each solves its own game with the true parameters of
// everyone), obstacles move by their models with zero input, and every autonomous
// car applies an input given from outside (the first input of the plan its planner
// published, see PlanFollower). The perception-replay service steps it between
// world states; run_closed_loop is the one-process reference it is checked against.
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/metrics.hpp"

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace gpgstack::simulation {

struct TrafficSimulationOptions {
  /// The human drivers' planners (the scenario's solver options go in `solver`).
  planning::GpgPlannerOptions planner;
};

/// Sums over the steps taken so far, as RunResult has them.
struct TrafficTotals {
  double potential_shared_per_player = 0.0;
  double potential_shared_once = 0.0;
  double max_violation = 0.0;
  /// Smallest exact distance between two vehicles (one of them deciding) over the
  /// run, at the steps and between them (StepMetrics::min_distance); +inf before
  /// the first step.
  double min_distance = std::numeric_limits<double>::infinity();
};

class TrafficSimulation {
 public:
  /// `human_behaviour` is applied to every human that defines it. Throws
  /// std::invalid_argument for a behaviour the scenario does not define.
  TrafficSimulation(const scenario::Scenario& scenario, const std::string& human_behaviour,
                    TrafficSimulationOptions options);

  /// t: the number of steps taken.
  int step_index() const { return step_; }
  bool finished() const { return step_ >= steps_; }
  /// x_t of every vehicle, in the game's vehicle order.
  const std::vector<Eigen::Vector4d>& states() const { return states_; }
  /// u_{t−1} of every vehicle: what it applied over the last step (zero at t = 0).
  const std::vector<Eigen::Vector2d>& last_inputs() const { return last_inputs_; }
  /// Vehicle indices of the autonomous players, whose inputs advance() takes.
  const std::vector<int>& autonomous_vehicles() const { return autonomous_; }
  const game::GameDefinition& definition() const { return definition_; }
  /// The true θ of every vehicle (the humans' behaviour applied).
  const std::vector<double>& true_parameters() const { return theta_true_; }

  /// Solves every human driver's game at x_t. Call once per step before advance();
  /// it needs nothing from the autonomous cars, so it may run while they plan.
  void plan_humans();

  /// Applies u_t (humans: their plans' first inputs, obstacles: zero, autonomous
  /// vehicles: `autonomous_inputs`, in autonomous_vehicles() order), evaluates the
  /// step's metrics at (x_t, u_t) and moves every vehicle one RK4 step. Throws
  /// std::logic_error when called without plan_humans() or after the last step,
  /// std::invalid_argument for a wrong number of inputs or a non-finite one.
  const StepMetrics& advance(const std::vector<Eigen::Vector2d>& autonomous_inputs);

  const TrafficTotals& totals() const { return totals_; }

 private:
  game::GameDefinition definition_;
  int steps_ = 0;
  std::vector<double> theta_true_;
  std::vector<int> autonomous_;
  int violation_vehicle_ = -1;
  std::vector<planning::GpgPlanner> humans_;  // one per human player
  std::vector<int> human_players_;            // their indices in definition_.players
  std::vector<Eigen::Vector4d> states_;
  std::vector<Eigen::Vector2d> last_inputs_, inputs_;
  StepMetrics metrics_;
  TrafficTotals totals_;
  int step_ = 0;
  bool humans_planned_ = false;
};

}  // namespace gpgstack::simulation
