#pragma once
// The online learner of an autonomous car when it runs apart from the car's
// planner (the learner service): it sees only world states, so it keeps a shadow
// of the car's planner, solving the car's game at every x_t with the same belief
// θ̂_t the planner uses, and when the next world state brings the inputs u_t every
// vehicle applied, turns that solve and those inputs into the learning observation
// of step t and updates θ̂. With the same states, beliefs and warm starts the
// shadow's solve is the planner's solve (bit for bit in the deterministic limit
// mode), so the estimates are those of the one-process closed loop.
#include "gpgstack/learning/online_learner.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace gpgstack::simulation {

class ShadowBeliefLearner {
 public:
  /// Learns for the autonomous vehicle `vehicle` (index into the scenario's
  /// vehicles) starting from the belief `theta0`. Throws std::invalid_argument when
  /// the scenario has no learning section or `vehicle` is not an autonomous player.
  ShadowBeliefLearner(const scenario::Scenario& scenario, int vehicle, std::vector<double> theta0,
                      planning::GpgPlannerOptions planner);

  struct Update {
    learning::OnlineLearner::Update learner;  ///< updated = false until L observations
    /// False when the update was not finite or did not converge (and the learner
    /// applies no unconverged update): θ̂ was kept, `rejected` says why.
    bool accepted = true;
    std::string rejected;
    double seconds = 0.0;  ///< wall time of the update
  };

  /// Whether a shadow solve waits for the inputs that follow it.
  bool has_pending() const { return pending_; }
  /// Step t's update from u_t (per vehicle, the world state of t + 1's last
  /// inputs) and the shadow solve at x_t. Throws std::logic_error without a pending
  /// solve, std::invalid_argument for a wrong number of inputs.
  const Update& learn(const std::vector<Eigen::Vector2d>& applied);
  /// Solves the car's game at x_t with the current θ̂ (after learn() for t − 1).
  const solver::AlmStats& shadow_solve(const std::vector<Eigen::Vector4d>& states);
  /// Learns the parameters `learned` (θ indices) from the next update on: the set
  /// changes when another autonomous car's shared parameters expire or come back.
  /// The stored observations are dropped. Throws std::invalid_argument for an
  /// index outside θ or one listed twice.
  void set_learned(std::vector<int> learned);
  /// Sets θ (the known entries: shared values, the car's own) for the next shadow
  /// solve; the learned entries should be passed as theta() has them.
  void set_parameters(const std::vector<double>& theta) { shadow_.set_parameters(theta); }
  /// Forgets the pending solve (a world state was missed: its inputs would belong
  /// to another step).
  void drop_pending() { pending_ = false; }

  const std::vector<double>& theta() const { return shadow_.parameters(); }
  int vehicle() const { return vehicle_; }
  /// Indices into θ of the learned parameters (the scenario's `learned` lists).
  const std::vector<int>& learned() const;

 private:
  planning::GpgPlanner shadow_;
  std::unique_ptr<learning::OnlineLearner> learner_;
  learning::OnlineLearnerOptions options_;
  int vehicle_ = -1;
  bool pending_ = false;
  Update update_;
};

}  // namespace gpgstack::simulation
