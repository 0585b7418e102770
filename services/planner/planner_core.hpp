#pragma once
// The planner service's car without its I/O: the car::Car of one autonomous car
// with the beliefs it plans with (its own configuration, what the other cars
// share, what its learner estimates), solved from world-state messages. The
// solve thread calls solve() and the belief updates; the cycle thread decides
// and falls back through car() (car::Car's thread halves). PlannerNode wires it to
// DDS; tests drive it directly.
#include "gpgstack/car/car.hpp"
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/world_state.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/parameter_composer.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace gpgstack::planner {

/// Which plans the service's car applies: the game's default (car::
/// default_acceptance), except that with the product form a car on a deadline
/// (realtime limits) applies converged plans only and otherwise shifts its last
/// one; deterministic runs apply every plan, as the paper's protocol and the
/// one-process reference do.
car::PlanAcceptance service_acceptance(const game::GameDefinition& def, solver::LimitMode limits);

class PlannerCore {
 public:
  /// Plans for `vehicle` (an autonomous player) believing `belief` of the humans
  /// and, of the other autonomous cars while they share nothing, their behaviour
  /// `unshared_belief` where they define it (empty: the scenario's values).
  /// `limits` Deterministic drops the scenario's wall-clock caps.
  PlannerCore(const scenario::Scenario& scenario, int vehicle, const std::string& belief,
              solver::LimitMode limits, const std::string& unshared_belief = {},
              std::int64_t loaded_ns = 0);

  int vehicle() const { return car_.vehicle(); }
  const game::GameDefinition& definition() const { return car_.definition(); }
  const std::vector<double>& parameters() const { return car_.planner().parameters(); }
  /// Where each player's parameters come from (sharing::ParameterComposer).
  const sharing::ParameterComposer& beliefs() const { return composer_; }
  /// The car: decide(), fall_back() and the contingency are the cycle thread's.
  car::Car& car() { return car_; }
  const car::Car& car() const { return car_; }

  /// Writes the estimates into the beliefs. Throws std::invalid_argument naming the
  /// problem (unknown vehicle, wrong sizes, not finite, this car's own); the
  /// beliefs are then kept.
  void apply_estimates(const messages::ParameterEstimates& estimates);
  /// The other cars' shared values valid now, `valid[0 .. count)`.
  void set_shared(const std::vector<messages::VehicleParameters>& valid, std::size_t count);
  /// Changes this car's own parameter θ[index] (a parameter of the car): what it
  /// shares from now on. Throws std::invalid_argument for another car's index.
  void set_own_parameter(int index, double value);

  /// Solves from `world` with at most `budget` of wall time (nothing: the limit
  /// mode's caps only): car::Car::solve, with where each player's parameters came
  /// from and their age in the plan's predictions. Throws std::invalid_argument
  /// for a world state that is not the game's (unknown or missing vehicle, wrong
  /// role or size, NaN).
  const car::SolvedPlan& solve(const messages::WorldState& world,
                               std::optional<std::chrono::nanoseconds> budget);
  /// The same from a world state already converted (conversions::from_world_state)
  /// of cycle `cycle`, stamped `world_stamp_ns`.
  const car::SolvedPlan& solve(const conversions::GameState& state, std::uint64_t cycle,
                               std::int64_t world_stamp_ns,
                               std::optional<std::chrono::nanoseconds> budget);

 private:
  car::Car car_;
  sharing::ParameterComposer composer_;
  solver::Seconds max_time_{0.0};  // the limit mode's cap
  conversions::GameState state_;
};

}  // namespace gpgstack::planner
