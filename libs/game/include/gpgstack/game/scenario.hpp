#pragma once
// A scenario file (YAML, see config/scenarios/merging.yaml) turned into a game
// definition, initial states, the human drivers' behaviours, the learned
// parameters and the solver options. Every fact of a scenario lives in its file.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <Eigen/Core>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gpgstack::game {

/// A malformed scenario: the message names the file, the line and the key.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Named parameter values of one vehicle, e.g. a human's "stubborn" behaviour.
struct Behaviour {
  std::string name;
  int vehicle = 0;
  std::vector<std::pair<int, double>> values;  ///< (θ index, value)
};

/// How an autonomous car learns the human parameters (scenario key `learning`).
struct LearningSettings {
  bool enabled = false;           ///< the scenario has a learning section
  int observations = 1;           ///< L
  double regularization = 0.5;    ///< ξ
  double constraint_scale = 10.0; ///< every learning constraint ×scale
  bool negate_multipliers = true; ///< warm start μ = max(0, −y) ("negated") or max(0, y) ("as_is")
  bool fit_bound_multipliers = false;  ///< warm start μb to explain inputs on bounds (else 0)
  solver::AlmSolver::Options solver;
};

struct Scenario {
  std::string name;
  int steps = 0;  ///< closed-loop steps
  GameDefinition game;
  std::vector<Eigen::Vector4d> initial_states;  ///< per vehicle
  std::vector<Behaviour> behaviours;
  std::vector<int> learned_parameters;  ///< θ indices inferred online
  solver::AlmSolver::Options solver;
  LearningSettings learning;

  /// The behaviour `name` of vehicle `vehicle`; throws ScenarioError if absent.
  const Behaviour& behaviour(int vehicle, const std::string& name) const;
  /// θ with a behaviour applied.
  std::vector<double> with_behaviour(std::vector<double> theta, const Behaviour& b) const;
};

Scenario load_scenario(const std::string& path);
/// `origin` names the source in error messages.
Scenario parse_scenario(const std::string& yaml, const std::string& origin);

}  // namespace gpgstack::game
