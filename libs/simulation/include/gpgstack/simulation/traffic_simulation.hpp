#pragma once
// The world the planners of a scenario drive in, one step at a time: human drivers
// (as modelled) each solve their own game with the true parameters of everyone,
// obstacles move by their models with zero input, and every autonomous car
// applies an input given from outside (what its car::Car or, in the services, its
// controller applied). run_closed_loop is this world plus one Car per autonomous
// car; the perception-replay service steps it between world states.
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/metrics.hpp"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace gpgstack::simulation {

struct TrafficSimulationOptions {
  /// The human drivers' planners (the scenario's solver options go in `solver`).
  planning::GpgPlannerOptions planner;
  /// Sub-steps per step at which the minimum distance is measured.
  int distance_substeps = 8;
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
  /// The pair (vehicle indices) and step where it was measured.
  std::array<int, 2> closest_pair{-1, -1};
  int closest_step = -1;
};

class TrafficSimulation {
 public:
  /// `human_behaviour` is applied to every human that defines it (empty: the
  /// file's parameters, for a scene without humans). Throws std::invalid_argument
  /// for a behaviour the scenario does not define.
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
  /// The planner of player `player` (an index into the game's players) when it is
  /// a human, else nullptr: its last solve's stats, solution and predictions.
  planning::GpgPlanner* human_planner(int player);
  /// Wall time of player `player`'s last plan_humans() solve [s] (0: not a human).
  double human_solve_seconds(int player) const;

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
  int distance_substeps_ = 8;
  std::vector<planning::GpgPlanner> humans_;  // one per human player
  std::vector<int> human_players_;            // their indices in definition_.players
  std::vector<int> human_of_player_;          // per player: index into humans_, or -1
  std::vector<double> human_seconds_;         // per human: its last solve's wall time
  std::vector<Eigen::Vector4d> states_;
  std::vector<Eigen::Vector2d> last_inputs_, inputs_;
  StepMetrics metrics_;
  TrafficTotals totals_;
  int step_ = 0;
  bool humans_planned_ = false;
};

}  // namespace gpgstack::simulation
