#pragma once
// The closed loop's BeliefLearner backed by the KKT online learner: turns what the
// autonomous car saw at a step (states, applied inputs, its own GPG solve) into a
// learning observation and returns the updated belief.
#include "gpgstack/learning/online_learner.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"

namespace gpgstack::simulation {

class OnlineBeliefLearner final : public BeliefLearner {
 public:
  /// Learns what scenario.learning says; throws std::invalid_argument without it.
  explicit OnlineBeliefLearner(const scenario::Scenario& scenario);

  std::vector<double> update(const Observation& observation, double& seconds) override;
  const learning::OnlineLearner::Update& last() const { return last_; }
  const solver::AlmStats* last_stats() const override { return &last_.stats; }

 private:
  std::unique_ptr<learning::OnlineLearner> learner_;
  learning::OnlineLearner::Update last_;
};

/// One learner per autonomous car of the scenario (players order), and the
/// pointers run_closed_loop takes; the owners must outlive the run.
struct OnlineLearners {
  std::vector<std::unique_ptr<OnlineBeliefLearner>> owned;
  std::vector<BeliefLearner*> pointers;
};
OnlineLearners make_online_learners(const scenario::Scenario& scenario);

}  // namespace gpgstack::simulation
