#include "gpgstack/simulation/online_belief_learner.hpp"

#include <chrono>
#include <stdexcept>

namespace gpgstack::simulation {


OnlineBeliefLearner::OnlineBeliefLearner(const game::Scenario& scenario) {
  if (!scenario.learning.enabled)
    throw std::invalid_argument("scenario '" + scenario.name + "' has no learning section");
  if (scenario.learned_parameters.empty())
    throw std::invalid_argument("scenario '" + scenario.name + "' declares no learned parameters");
  const game::GpgProblem layout_source(scenario.game);
  learning::OnlineLearnerOptions options;
  options.observations = scenario.learning.observations;
  options.regularization = scenario.learning.regularization;
  options.constraint_scale = scenario.learning.constraint_scale;
  options.negate_multipliers = scenario.learning.negate_multipliers;
  options.fit_bound_multipliers = scenario.learning.fit_bound_multipliers;
  options.solver = scenario.learning.solver;
  learner_ = std::make_unique<learning::OnlineLearner>(layout_source.shared_definition(),
                                                       layout_source.shared_layout(),
                                                       scenario.learned_parameters, options);
}

std::vector<double> OnlineBeliefLearner::update(const Observation& observation, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  planning::GpgPlanner& car = *observation.planner;
  learning::Observation obs = learning::make_observation(car.problem(), car.solution(),
                                                         *observation.applied);
  last_ = learner_->observe(std::move(obs), car.parameters());
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return last_.theta;
}

}  // namespace gpgstack::simulation
