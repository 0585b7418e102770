#pragma once
// A scenario file (YAML, see config/scenarios/merging.yaml) turned into a game
// definition, initial states, the human drivers' behaviours, the solver options and
// the online learner's options. Every fact of a scenario lives in its file.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/learning/online_learner.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gpgstack::scenario {

/// Named parameter values of one vehicle, e.g. a human's "stubborn" behaviour.
struct Behaviour {
  std::string name;
  int vehicle = 0;
  std::vector<std::pair<int, double>> values;  ///< (θ index, value)
};

/// What an autonomous car is in the scene to do, so that a run can say whether it
/// did it (simulation::measure_progress): a car that keeps its margin by never
/// arriving has failed too.
struct Goal {
  enum class Type {
    /// Reach the lane centred at lane_y, within lateral_tolerance, heading along
    /// the road within heading_tolerance (a merge or lane change).
    Lane,
    /// Get wholly ahead of `vehicle` along the road (its front behind the car's
    /// rear), then back into any lane with the heading settled (an overtake).
    Pass,
    /// Reach x ≥ x along the road.
    Reach,
  };
  int vehicle = -1;  ///< whose goal
  Type type = Type::Lane;
  double lane_y = 0.0;
  int other = -1;                  ///< Pass: the vehicle to pass
  double x = 0.0;                  ///< Reach
  double lateral_tolerance = 0.5;  ///< m
  double heading_tolerance = 0.1;  ///< rad
};

inline constexpr names::NameTable kGoalTypeNames{
    std::pair{Goal::Type::Lane, std::string_view("lane")},
    std::pair{Goal::Type::Pass, std::string_view("pass")},
    std::pair{Goal::Type::Reach, std::string_view("reach")}};

struct Scenario {
  std::string name;
  int steps = 0;  ///< closed-loop steps
  game::GameDefinition game;
  std::vector<Eigen::Vector4d> initial_states;  ///< per vehicle
  std::vector<Behaviour> behaviours;
  /// The autonomous cars' goals (their `goal` keys), in vehicle order.
  std::vector<Goal> goals;
  /// The GPG solver of every planning vehicle.
  solver::AlmSolver::Options solver;
  /// The autonomous cars' online learner (the file's `learning` section with the
  /// vehicles' `learned` lists); absent when the scenario learns nothing.
  std::optional<learning::OnlineLearnerOptions> learning;
  /// θ indices of autonomous cars' parameters (their `learned` lists) that the
  /// other autonomous cars learn while that car's shared parameters are missing or
  /// expired; they are not in learning->problem.learned (the humans' lists).
  std::vector<int> learned_when_unshared;

  /// What the autonomous car `vehicle` learns when the autonomous cars `unshared`
  /// have no valid shared parameters: the humans' learned parameters and those
  /// cars' learned_when_unshared entries (never its own), in θ order.
  std::vector<int> learned_for(int vehicle, const std::vector<int>& unshared) const;

  /// The behaviour `name` of vehicle `vehicle`; throws std::invalid_argument
  /// naming the behaviours it has when absent.
  const Behaviour& behaviour(int vehicle, const std::string& name) const;
  /// θ with a behaviour applied.
  std::vector<double> with_behaviour(std::vector<double> theta, const Behaviour& b) const;
  /// The file's θ with the behaviour `behaviour` applied to every human vehicle that
  /// defines it: the true parameters of a run, or an autonomous car's belief of
  /// them. Throws std::invalid_argument when no human defines it.
  std::vector<double> with_human_behaviour(const std::string& behaviour) const;
  /// The initial θ of the autonomous car `vehicle`'s game: its own values, the
  /// humans' behaviour `belief`, and for the other autonomous cars their
  /// behaviour `unshared_belief` where they define it (what the car believes of
  /// them while they share nothing; empty: the file's values). Throws
  /// std::invalid_argument for a vehicle that is no autonomous player or a
  /// behaviour no human (no other car) defines.
  std::vector<double> beliefs_of(int vehicle, const std::string& belief,
                                 const std::string& unshared_belief) const;
  /// Whether vehicle index `vehicle` is an autonomous player (decides in the game).
  bool is_autonomous_player(int vehicle) const;
  /// The autonomous player named `name_or_id` (its name, or its index as digits).
  /// Throws std::invalid_argument naming the scenario's autonomous vehicles when it
  /// is none of them.
  int autonomous_player(const std::string& name_or_id) const;
};

/// Reads a scenario file; throws config::ConfigError "<file>:<line>: <key>: <reason>"
/// for anything malformed, unknown or physically meaningless (see scenario_limits.hpp).
Scenario load_scenario(const std::string& path);
/// The same from text; `origin` names the source in error messages.
Scenario parse_scenario(const std::string& yaml, const std::string& origin);

}  // namespace gpgstack::scenario
