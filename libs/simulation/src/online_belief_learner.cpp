#include "gpgstack/simulation/online_belief_learner.hpp"

#include <chrono>
#include <stdexcept>

namespace gpgstack::simulation {

OnlineBeliefLearner::OnlineBeliefLearner(const scenario::Scenario& scenario) {
  if (!scenario.learning)
    throw std::invalid_argument("scenario '" + scenario.name + "' has no learning section");
  const game::GpgProblem layout_source(scenario.game);
  learner_ = std::make_unique<learning::OnlineLearner>(
      layout_source.shared_definition(), layout_source.shared_layout(), *scenario.learning);
}

std::vector<double> OnlineBeliefLearner::update(const Observation& observation, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  planning::GpgPlanner& car = *observation.planner;
  learning::Observation obs =
      learning::make_observation(car.problem(), car.solution(), *observation.applied);
  last_ = learner_->observe(std::move(obs), car.parameters());
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The learner service's rule (ShadowBeliefLearner): an update that may not
  // replace the belief leaves the previous one.
  if (!learning::OnlineLearner::rejection(last_, car.parameters().size()).empty())
    return car.parameters();
  return last_.theta;
}

OnlineLearners make_online_learners(const scenario::Scenario& scenario) {
  OnlineLearners out;
  for (int v : scenario.game.players)
    if (scenario.game.vehicles[static_cast<std::size_t>(v)].role == game::VehicleRole::Autonomous) {
      out.owned.push_back(std::make_unique<OnlineBeliefLearner>(scenario));
      out.pointers.push_back(out.owned.back().get());
    }
  return out;
}

}  // namespace gpgstack::simulation
