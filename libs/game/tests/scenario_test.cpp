#include "gpgstack/game/scenario.hpp"
#include "scenario_fixture.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace gpgstack::game {
namespace {

using testing::merging_with;

TEST(Scenario, MergingFileGivesThePapersGame) {
  const Scenario s = load_scenario(testing::merging_path());
  EXPECT_EQ(s.name, "merging");
  EXPECT_EQ(s.steps, 55);
  EXPECT_DOUBLE_EQ(s.game.ts, 0.2);
  EXPECT_EQ(s.game.horizon, 15);
  ASSERT_EQ(s.game.vehicles.size(), 4u);
  EXPECT_EQ(s.game.players, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.game.vehicles[0].dynamics, DynamicsModel::KinematicBicycle);
  EXPECT_EQ(s.game.vehicles[1].dynamics, DynamicsModel::DoubleIntegrator);
  EXPECT_EQ(s.game.vehicles[2].dynamics, DynamicsModel::ConstantVelocity);
  EXPECT_EQ(s.game.vehicles[3].dynamics, DynamicsModel::Stationary);
  EXPECT_EQ(s.initial_states[0], Eigen::Vector4d(3, 3, 0, 5));
  EXPECT_EQ(s.initial_states[3], Eigen::Vector4d(45, 3, 0, 0));
  EXPECT_EQ(s.game.parameters.size(), 5u);
  EXPECT_EQ(s.game.parameter_index(1, "headway"), 3);
  EXPECT_EQ(s.learned_parameters, (std::vector<int>{3, 4}));
  EXPECT_EQ(s.behaviour(1, "stubborn").values.front(), (std::pair<int, double>{3, 10.0}));
  EXPECT_EQ(s.game.private_terms.size(), 6u);
  EXPECT_EQ(s.game.shared_terms.size(), 1u);
  EXPECT_EQ(s.game.collision_pairs.size(), 5u);
  EXPECT_EQ(s.game.collision_pairs[1], (std::array<int, 2>{1, 2}));
  EXPECT_DOUBLE_EQ(s.solver.tolerance, 1e-3);
  EXPECT_DOUBLE_EQ(s.solver.constraint_tolerance, 1e-2);
  EXPECT_DOUBLE_EQ(s.solver.quadratic_penalty.initial_penalty, 0.1);
  EXPECT_DOUBLE_EQ(s.solver.quadratic_penalty.update_factor, 5.0);
  EXPECT_EQ(s.solver.inner.max_iterations, 500);
  EXPECT_EQ(s.solver.inner.lbfgs.memory, 20);
}

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "merging.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Scenario, MalformedFilesGiveErrorsNamingLineAndKey) {
  EXPECT_NE(error_of(merging_with("horizon: 15", "horizon_steps: 15"))
                .find("merging.yaml:5: (top level).horizon: missing"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("- [yellow, blue]", "- [yellow, green]"))
                .find("collision.pairs[1]: unknown vehicle 'green'"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("input_lower: [-2.0]", "input_lower: [-2.0, 1.0]"))
                .find("vehicles[1].input_lower: expected a list of 1 numbers"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("dynamics: double_integrator", "dynamics: hovercraft"))
                .find("unknown dynamics model 'hovercraft'"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("[0.0, 0.0, 0.0, 5.0]", "[0.0, .nan, 0.0, 5.0]"))
                .find("vehicles[1].initial_state[1]: must be finite"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("weight: headway}", "weight: patience}"))
                .find("vehicles[1].costs[0].weight: expected a number or the name of a parameter"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("horizon: 15", "horizon: -3")).find("horizon: -3 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("tolerance: 1.0e-3", "tolerance: -1")).find("alm.tolerance = -1"),
            std::string::npos);
  EXPECT_NE(error_of("vehicles: [").find("merging.yaml:1: not valid YAML"), std::string::npos);
  EXPECT_NE(error_of(merging_with("{type: proximity, between", "{type: lane, lane_y: 0, between"))
                .find("shared costs must be of type proximity"),
            std::string::npos);
  // The line number points at the offending entry.
  const std::string bad_role = error_of(merging_with("role: human", "role: pedestrian"));
  EXPECT_NE(bad_role.find("merging.yaml:43: vehicles[1].role"), std::string::npos) << bad_role;
  EXPECT_THROW(load_scenario("no/such/file.yaml"), ScenarioError);
}

// The work limits of the deterministic mode (solver[.inner].max_evaluations and
// learning.solver[.inner].max_evaluations); unlimited when absent.
TEST(Scenario, WorkLimitsAreReadNextToTheTimeCaps) {
  const Scenario s = load_scenario(testing::merging_path());
  EXPECT_EQ(s.solver.max_evaluations, 9000);
  EXPECT_EQ(s.solver.inner.max_evaluations, 9000);
  EXPECT_EQ(s.learning.solver.max_evaluations, 3700);
  EXPECT_EQ(s.learning.solver.inner.max_evaluations, 3700);
  const Scenario unlimited =
      parse_scenario(merging_with("max_evaluations: 9000          #", "#"), "unlimited");
  EXPECT_EQ(unlimited.solver.max_evaluations, std::numeric_limits<int>::max());
  EXPECT_NE(error_of(merging_with("max_evaluations: 9000", "max_evaluations: 0"))
                .find("solver.max_evaluations: 0 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(merging_with("max_evaluations: 3700", "max_evaluations: 2.5"))
                .find("learning.solver.max_evaluations: expected an integer"),
            std::string::npos);
}

}  // namespace
}  // namespace gpgstack::game
