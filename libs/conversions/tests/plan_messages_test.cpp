#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace gpgstack::conversions {
namespace {

scenario::Scenario merging() { return scenario::load_scenario(scenario::testing::merging_path()); }

TEST(PlanMessages, APlanCarriesTheInputsAndEveryVehiclesPrediction) {
  const scenario::Scenario s = merging();
  game::GpgProblem problem(s.game);
  problem.set_initial_states(s.initial_states);
  solver::Vec u = solver::Vec::Constant(problem.dimensions().n, 0.1);
  solver::AlmStats stats;
  stats.outer_iterations = 3;
  stats.objective = 1.5;
  messages::Plan plan;
  plan.stamp_ns = 1;
  plan.world_stamp_ns = 1;
  plan.status = messages::PlanStatus::Solved;
  fill_plan(problem, 0, u, stats, plan);
  EXPECT_EQ(plan.horizon, s.game.horizon);
  EXPECT_EQ(plan.step_time, s.game.ts);
  ASSERT_EQ(plan.predictions.size(), s.game.vehicles.size());
  for (std::size_t v = 0; v < s.game.vehicles.size(); ++v) {
    const auto& x = problem.trajectory(u, static_cast<int>(v));
    EXPECT_EQ(plan.predictions[v].vehicle_id, static_cast<int>(v));
    EXPECT_EQ(plan.predictions[v].states[4 * 5 + 1], x[5][1]);
    EXPECT_EQ(plan.predictions[v].states[0], s.initial_states[v][0]);
  }
  EXPECT_EQ(plan.solver.outer_iterations, 3);
  EXPECT_EQ(messages::validate(plan), "");
  EXPECT_THROW(fill_plan(problem, 2, u, stats, plan), std::invalid_argument);  // an obstacle
  EXPECT_THROW(fill_plan(problem, 0, solver::Vec::Zero(3), stats, plan), std::invalid_argument);
}

TEST(PlanMessages, EstimatesRoundTripIntoTheGamesParameterVector) {
  const scenario::Scenario s = merging();
  std::vector<double> theta = s.with_human_behaviour("stubborn");
  const std::vector<int> learned = s.learning->problem.learned;
  messages::ParameterEstimates msg;
  fill_estimates(s.game, theta, learned, msg);
  ASSERT_EQ(msg.estimates.size(), 1u);  // yellow is the only human
  EXPECT_EQ(msg.estimates[0].vehicle_id, 1);
  EXPECT_EQ(msg.estimates[0].learned.size(), learned.size());
  EXPECT_EQ(messages::validate(msg), "");
  std::vector<double> back = s.game.parameter_values();
  apply_estimates(s.game, msg, back);
  for (std::size_t j = 0; j < theta.size(); ++j)
    if (s.game.parameters[j].vehicle == 1) {
      EXPECT_EQ(back[j], theta[j]) << j;
    }
}

TEST(PlanMessages, EstimatesThatAreNotTheGamesAreRefusedAndChangeNothing) {
  const scenario::Scenario s = merging();
  const std::vector<double> theta0 = s.game.parameter_values();
  messages::ParameterEstimates good;
  fill_estimates(s.game, theta0, s.learning->problem.learned, good);
  auto refused = [&](messages::ParameterEstimates m, const std::string& must_name) {
    std::vector<double> theta = theta0;
    try {
      apply_estimates(s.game, m, theta);
      ADD_FAILURE() << "accepted, expected: " << must_name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(must_name), std::string::npos) << e.what();
    }
    EXPECT_EQ(theta, theta0);
  };
  auto m = good;
  m.estimates[0].vehicle_id = 7;
  refused(m, "no such vehicle");
  m = good;
  m.estimates[0].vehicle_id = 2;
  refused(m, "'blue' is an obstacle, not a player");
  m = good;
  m.estimates[0].parameters.pop_back();
  refused(m, "parameters, 'yellow' has");
  m = good;
  m.estimates[0].parameters[0] = std::numeric_limits<double>::quiet_NaN();
  refused(m, "parameters[0] is not finite");
}

}  // namespace
}  // namespace gpgstack::conversions
