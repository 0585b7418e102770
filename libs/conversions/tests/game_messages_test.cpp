#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/messages/limits.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/scenario/scenario_limits.hpp"

#include <gtest/gtest.h>

namespace gpgstack::conversions {
namespace {

// Every scenario the reader accepts fits the messages' wire bounds.
constexpr std::size_t as_size(int n) { return static_cast<std::size_t>(n); }
static_assert(as_size(scenario::limits::kMaxVehicles) <= messages::limits::kMaxVehicles);
static_assert(as_size(scenario::limits::kMaxVehicles) <=
              messages::limits::kMaxPlayers);  // players ⊆ vehicles
static_assert(scenario::limits::kMaxHorizon <= messages::limits::kMaxHorizon);
static_assert(as_size(scenario::limits::kMaxParametersPerVehicle) <=
              messages::limits::kMaxParameters);

scenario::Scenario merging() { return scenario::load_scenario(scenario::testing::merging_path()); }

TEST(Conversions, EveryRoleMapsToTheSameNameBothWays) {
  for (const auto& [role, name] : game::kVehicleRoleNames.entries) {
    const messages::VehicleRole wire = to_message(role);
    EXPECT_EQ(messages::kVehicleRoleNames.name(wire), name);
    EXPECT_EQ(from_message(wire), role);
  }
  EXPECT_EQ(game::kVehicleRoleNames.entries.size(), messages::kVehicleRoleNames.entries.size());
  EXPECT_THROW(from_message(static_cast<messages::VehicleRole>(7)), std::invalid_argument);
}

GameState moving_state(const scenario::Scenario& s) {
  GameState g{s.initial_states,
              std::vector<Eigen::Vector2d>(s.game.vehicles.size(), Eigen::Vector2d::Zero())};
  g.states[1] = {1.25, -0.5, 0.1, 4.75};
  g.last_inputs[0] = {0.5, -0.125};
  return g;
}

TEST(Conversions, WorldStateRoundTripsAndIsValid) {
  const scenario::Scenario s = merging();
  const GameState g = moving_state(s);
  const messages::WorldState w = to_world_state(s.game, g, 12, 34);
  EXPECT_TRUE(messages::validate(w).empty()) << messages::validate(w);
  ASSERT_EQ(w.vehicles.size(), 4u);
  EXPECT_EQ(w.cycle, 12u);
  EXPECT_EQ(w.vehicles[0].role, messages::VehicleRole::Autonomous);
  EXPECT_EQ(w.vehicles[1].role, messages::VehicleRole::Human);
  EXPECT_EQ(w.vehicles[3].role, messages::VehicleRole::Obstacle);
  EXPECT_DOUBLE_EQ(w.vehicles[1].length, 4.0);
  const GameState back = from_world_state(s.game, w);
  EXPECT_EQ(back.states, g.states);
  EXPECT_EQ(back.last_inputs, g.last_inputs);
}

TEST(Conversions, WorldStateInAnyOrderIsMatchedById) {
  const scenario::Scenario s = merging();
  const GameState g = moving_state(s);
  messages::WorldState w = to_world_state(s.game, g, 0, 0);
  std::swap(w.vehicles[0], w.vehicles[3]);
  EXPECT_EQ(from_world_state(s.game, w).states, g.states);
}

std::string mismatch(const scenario::Scenario& s, void (*edit)(messages::WorldState&)) {
  messages::WorldState w = to_world_state(s.game, moving_state(s), 0, 0);
  edit(w);
  try {
    from_world_state(s.game, w);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Conversions, AWorldStateThatIsNotTheGamesIsRefused) {
  const scenario::Scenario s = merging();
  EXPECT_EQ(mismatch(s, [](messages::WorldState& w) { w.vehicles.pop_back(); }),
            "world state: vehicle 3 ('white') is missing");
  EXPECT_EQ(mismatch(s, [](messages::WorldState& w) { w.vehicles[2].id = 1; }),
            "world state: vehicles[2] (id 1): given twice");
  EXPECT_EQ(mismatch(s, [](messages::WorldState& w) { w.vehicles[2].id = 9; }),
            "world state: vehicles[2] (id 9): the game has no such vehicle (ids 0 to 3)");
  EXPECT_EQ(mismatch(s,
                     [](messages::WorldState& w) {
                       w.vehicles[1].role = messages::VehicleRole::Autonomous;
                     }),
            "world state: vehicles[1] (id 1): role autonomous, the game's 'yellow' is human");
  EXPECT_NE(mismatch(s, [](messages::WorldState& w) { w.vehicles[1].width = 3.0; }).find("size"),
            std::string::npos);
  // Found by tests/fuzz's fuzz_messages (corpus/messages/regression-nan-width): a NaN
  // size compared unequal to nothing and passed as the game's.
  EXPECT_NE(mismatch(s, [](messages::WorldState& w) { w.vehicles[2].width = std::nan(""); })
                .find("world state: vehicles[2] (id 2): size 4.000000 x nan m"),
            std::string::npos);
  EXPECT_NE(mismatch(s, [](messages::WorldState& w) { w.vehicles[0].length = std::nan(""); })
                .find("size nan x"),
            std::string::npos);
  EXPECT_EQ(mismatch(s, [](messages::WorldState& w) { w.vehicles[1].px = std::nan(""); }),
            "world state: vehicles[1] (id 1): not finite");
}

TEST(Conversions, PlanInputsAreTheVehiclesStagesPadded) {
  const scenario::Scenario s = merging();
  const game::GameLayout layout(s.game);
  solver::Vec u(layout.dims.n);
  for (solver::Index i = 0; i < u.size(); ++i) u[i] = static_cast<double>(i);
  const std::vector<double> red = plan_inputs(layout, 0, u);
  ASSERT_EQ(red.size(), 30u);
  EXPECT_EQ(red[0], u[layout.input_index(0, 0)]);
  EXPECT_EQ(red[1], u[layout.input_index(0, 0) + 1]);
  EXPECT_EQ(red[28], u[layout.input_index(0, 14)]);
  const std::vector<double> yellow = plan_inputs(layout, 1, u);
  EXPECT_EQ(yellow[2], u[layout.input_index(1, 1)]);
  EXPECT_EQ(yellow[3], 0.0);  // the double integrator has one input
  EXPECT_THROW(plan_inputs(layout, 2, u), std::invalid_argument);  // blue is an obstacle
  messages::Plan plan;
  plan.inputs = red;
  EXPECT_EQ(first_input(plan), Eigen::Vector2d(red[0], red[1]));
}

TEST(Conversions, SolverFiguresComeFromTheStats) {
  solver::AlmStats stats;
  stats.status = solver::SolverStatus::Converged;
  stats.outer_iterations = 3;
  stats.inner.iterations = 42;
  stats.epsilon = 1e-4;
  stats.delta = 2e-3;
  stats.delta_penalty = 5e-3;
  stats.objective = 1.5;
  stats.elapsed = solver::Seconds(0.0025);
  const messages::SolverFigures f = solver_figures(stats);
  EXPECT_DOUBLE_EQ(f.solve_time_ms, 2.5);
  EXPECT_EQ(f.inner_iterations, 42);
  EXPECT_DOUBLE_EQ(f.constraint_violation, 5e-3);
  EXPECT_EQ(f.solver_status, static_cast<int>(solver::SolverStatus::Converged));
}

}  // namespace
}  // namespace gpgstack::conversions
