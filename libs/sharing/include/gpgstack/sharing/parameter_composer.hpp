#pragma once
// The parameters θ of one autonomous car's game, composed per player from where
// the best values come from, and for each player that source and when its values
// were made:
//   - the car itself: its own configuration;
//   - another autonomous car with a valid shared value: that value (Shared);
//   - a car or a human the learner estimates: the estimate (Learned); a car
//     whose shared value expired keeps that last value as where learning starts;
//   - anyone else: the scenario's value with the configured belief (ScenarioDefault).
// The planner and the learner's shadow compose θ the same way, so with the same
// inputs they solve the same game.
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"

#include <cstdint>
#include <vector>

namespace gpgstack::sharing {

class ParameterComposer {
 public:
  /// For the car `own_vehicle`; `base` is θ of the scenario with the car's
  /// beliefs applied, loaded at `loaded_ns`. Throws std::invalid_argument for a θ
  /// of the wrong size or a vehicle that is no autonomous car.
  ParameterComposer(const game::GameDefinition& def, int own_vehicle, std::vector<double> base,
                    std::int64_t loaded_ns);

  /// Takes the learner's estimates. An estimate of a car with a valid shared
  /// value is not used: the shared value wins, and when it expires learning
  /// starts again from it. Throws
  /// std::invalid_argument naming the problem (conversions::apply_estimates' checks,
  /// or an estimate of this car itself); nothing changes then.
  void apply_estimates(const messages::ParameterEstimates& estimates);
  /// Empty when apply_estimates would take `estimates`, else what it would throw:
  /// an estimate of this car itself, or conversions::estimates_problem's reason.
  /// Reads only the game and this car's id (safe beside a solve on another thread).
  std::string estimates_problem(const messages::ParameterEstimates& estimates) const;
  /// The shared values valid now: `valid[0 .. count)` (others' only, checked by a
  /// SharedParameterTable). A car that had one before and is not among them is
  /// treated like a human from now on: learned, starting from its last value.
  void set_shared(const std::vector<messages::VehicleParameters>& valid, std::size_t count);

  /// Changes this car's own θ[index] (its configuration changed). Throws
  /// std::invalid_argument for an index that is not one of the car's parameters.
  void set_own_parameter(int index, double value);

  const std::vector<double>& theta() const { return theta_; }
  messages::ParameterSource source(int vehicle) const {
    return sources_[static_cast<std::size_t>(vehicle)];
  }
  /// When vehicle's values were made (sent, estimated, loaded) on the stamp clock.
  std::int64_t made_ns(int vehicle) const { return made_[static_cast<std::size_t>(vehicle)]; }
  /// Seconds from made_ns to `now_ns`, at least 0.
  double age_s(int vehicle, std::int64_t now_ns) const;
  /// Whether vehicle's values are a shared value valid at the last set_shared.
  bool shared(int vehicle) const { return shared_[static_cast<std::size_t>(vehicle)] != 0; }

 private:
  void compose();
  /// The one check estimates_problem adds to conversions::estimates_problem.
  std::string own_estimate_problem(const messages::ParameterEstimates& estimates) const;

  const game::GameDefinition& def_;
  int own_;
  std::vector<double> estimated_;  // base with the estimates written in
  std::vector<double> theta_;      // estimated_ with the valid shared values written in
  std::vector<messages::ParameterSource> sources_;
  std::vector<std::int64_t> made_;
  std::vector<char> shared_;
  std::vector<messages::VehicleParameters> shared_values_;  // by vehicle (valid when shared_)
};

}  // namespace gpgstack::sharing
