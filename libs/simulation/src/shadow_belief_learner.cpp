#include "gpgstack/simulation/shadow_belief_learner.hpp"

#include <chrono>
#include <stdexcept>

namespace gpgstack::simulation {
namespace {

const game::GameDefinition& checked(const scenario::Scenario& s, int vehicle) {
  if (!s.learning) throw std::invalid_argument("scenario '" + s.name + "' has no learning section");
  if (!s.is_autonomous_player(vehicle))
    throw std::invalid_argument("learner: vehicle " + std::to_string(vehicle) +
                                " is not an autonomous player of scenario '" + s.name + "'");
  return s.game;
}

}  // namespace

ShadowBeliefLearner::ShadowBeliefLearner(const scenario::Scenario& scenario, int vehicle,
                                         std::vector<double> theta0,
                                         planning::GpgPlannerOptions planner)
    : shadow_(checked(scenario, vehicle), std::move(theta0), planner),
      options_(*scenario.learning),
      vehicle_(vehicle) {
  learner_ = std::make_unique<learning::OnlineLearner>(shadow_.problem().shared_definition(),
                                                       shadow_.problem().shared_layout(), options_);
}

void ShadowBeliefLearner::set_learned(std::vector<int> learned) {
  learning::OnlineLearnerOptions next = options_;
  next.problem.learned = std::move(learned);
  if (const std::string e = next.problem.check(shadow_.parameters().size()); !e.empty())
    throw std::invalid_argument("learner: " + e);
  options_ = std::move(next);
  learner_ = std::make_unique<learning::OnlineLearner>(shadow_.problem().shared_definition(),
                                                       shadow_.problem().shared_layout(), options_);
}

const std::vector<int>& ShadowBeliefLearner::learned() const { return options_.problem.learned; }

const ShadowBeliefLearner::Update& ShadowBeliefLearner::learn(
    const std::vector<Eigen::Vector2d>& applied) {
  if (!pending_) throw std::logic_error("learner: no shadow solve waits for these inputs");
  pending_ = false;
  const auto start = std::chrono::steady_clock::now();
  learning::Observation obs =
      learning::make_observation(shadow_.problem(), shadow_.solution(), applied);
  update_ = Update{};
  update_.learner = learner_->observe(std::move(obs), shadow_.parameters());
  update_.rejected =
      learning::OnlineLearner::rejection(update_.learner, shadow_.parameters().size());
  update_.accepted = update_.rejected.empty();
  if (update_.accepted) shadow_.set_parameters(update_.learner.theta);
  update_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return update_;
}

const solver::AlmStats& ShadowBeliefLearner::shadow_solve(
    const std::vector<Eigen::Vector4d>& states) {
  const solver::AlmStats& stats = shadow_.plan(states);
  pending_ = true;
  return stats;
}

}  // namespace gpgstack::simulation
