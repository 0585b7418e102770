#include "gpgstack/config/config_error.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace gpgstack::scenario {
namespace {

using testing::merging_text;
using testing::merging_with;

TEST(ScenarioReader, MergingFileGivesThePapersGame) {
  const Scenario s = load_scenario(testing::merging_path());
  EXPECT_EQ(s.name, "merging");
  EXPECT_EQ(s.steps, 55);
  EXPECT_DOUBLE_EQ(s.game.ts, 0.2);
  EXPECT_EQ(s.game.horizon, 15);
  ASSERT_EQ(s.game.vehicles.size(), 4u);
  EXPECT_EQ(s.game.players, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.game.vehicles[0].role, game::VehicleRole::Autonomous);
  EXPECT_EQ(s.game.vehicles[1].role, game::VehicleRole::Human);
  EXPECT_EQ(s.game.vehicles[0].dynamics, game::DynamicsModel::KinematicBicycle);
  EXPECT_EQ(s.game.vehicles[1].dynamics, game::DynamicsModel::DoubleIntegrator);
  EXPECT_EQ(s.game.vehicles[2].dynamics, game::DynamicsModel::ConstantVelocity);
  EXPECT_EQ(s.game.vehicles[3].dynamics, game::DynamicsModel::Stationary);
  EXPECT_EQ(s.initial_states[0], Eigen::Vector4d(3, 3, 0, 5));
  EXPECT_EQ(s.initial_states[3], Eigen::Vector4d(45, 3, 0, 0));
  EXPECT_EQ(s.game.parameters.size(), 5u);
  EXPECT_EQ(s.game.parameter_index(1, "headway"), 3);
  ASSERT_TRUE(s.learning.has_value());
  EXPECT_EQ(s.learning->problem.learned, (std::vector<int>{3, 4}));
  EXPECT_EQ(s.learning->problem.observations, 1);
  EXPECT_DOUBLE_EQ(s.learning->problem.regularization, 0.5);
  EXPECT_DOUBLE_EQ(s.learning->problem.constraint_scale, 10.0);
  EXPECT_TRUE(s.learning->negate_multipliers);
  EXPECT_EQ(s.learning->solver.inner.max_iterations, 100000);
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
  EXPECT_THROW(s.behaviour(1, "reckless"), std::invalid_argument);
}

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "merging.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

// The 1-based line of the merging file on which the occurrence `nth` (0-based) of
// `fragment` starts.
int line_of(const std::string& fragment, int nth = 0) {
  const std::string text = merging_text();
  std::size_t at = text.find(fragment);
  for (int i = 0; i < nth && at != std::string::npos; ++i) at = text.find(fragment, at + 1);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The merging file with occurrence `nth` of `from` replaced by `to`.
std::string merging_with_nth(const std::string& from, const std::string& to, int nth) {
  std::string text = merging_text();
  std::size_t at = text.find(from);
  for (int i = 0; i < nth && at != std::string::npos; ++i) at = text.find(from, at + 1);
  if (at == std::string::npos) return "replacement target not found: " + from;
  return text.replace(at, from.size(), to);
}

struct Edit {
  std::string from, to;
  int nth;            // which occurrence of `from`
  std::string error;  // expected after "merging.yaml:<line of from>: "
};

void expect_errors(const std::vector<Edit>& edits) {
  for (const Edit& e : edits) {
    const int line = line_of(e.from, e.nth);
    ASSERT_GT(line, 0) << "not in the merging file: " << e.from;
    EXPECT_EQ(error_of(merging_with_nth(e.from, e.to, e.nth)),
              "merging.yaml:" + std::to_string(line) + ": " + e.error)
        << e.from << " -> " << e.to;
  }
}

// A misspelt key in every section of the file is reported on its own line.
TEST(ScenarioReader, ATypoInEverySectionIsReportedWithItsLine) {
  const std::string misspelt = " looks like a misspelling of it)";
  expect_errors({
      {"steps: 55", "stesp: 55", 0, "steps: missing ('stesp' on this line" + misspelt},
      {"horizon: 15", "horizon_s: 3\nhorizon: 15", 0,
       "horizon_s: unknown key (expected scenario, sampling_time, horizon, steps, fallback_stages, "
       "road, vehicles, "
       "shared_costs, collision, solver, learning)"},
      {"upper_edge: 4.5", "upper_egde: 4.5", 0,
       "road.upper_edge: missing ('upper_egde' on this line" + misspelt},
      {"nose_scale: 10", "nose_scael: 10", 0,
       "collision.nose_scale: missing ('nose_scael' on this line" + misspelt},
      {"road_boundary: true", "road_boundry: true", 0,
       "vehicles[0].road_boundry: unknown key (expected name, role, dynamics, shape, friction, "
       "initial_state, input_lower, input_upper, road_boundary, parameters, costs, behaviours, "
       "goal, learned)"},
      {"width: 2.0}", "widht: 2.0}", 0,
       "vehicles[0].shape.width: missing ('widht' on this line" + misspelt},
      {"{type: lane, lane_y: 0.0, weight: lane}", "{type: lane, lane_y: 0.0, wieght: lane}", 0,
       "vehicles[0].costs[0].wieght: unknown key (expected type, weight, lane_y)"},
      {"stubborn: {headway: 10.0", "stubborn: {headwya: 10.0", 0,
       "vehicles[1].behaviours.stubborn.headwya: not a parameter of 'yellow'"},
      {"between: [red, yellow], kappa: 4.0", "between: [red, yellow], kapa: 4.0", 0,
       "shared_costs[0].kappa: missing ('kapa' on this line" + misspelt},
      {"  tolerance: 1.0e-3", "  tolerence: 1.0e-3", 0,
       "solver.tolerence: unknown key (expected tolerance, constraint_tolerance, "
       "initial_tolerance, "
       "tolerance_update_factor, max_iterations, max_time, max_evaluations, stall_iterations, "
       "stall_decrease, stall_min_violation, alm_penalty, "
       "quadratic_penalty, "
       "inner)"},
      {"alm_penalty: {initial: 0.1", "alm_penalty: {inital: 0.1", 0,
       "solver.alm_penalty.inital: unknown key (expected initial, update_factor, "
       "increase_threshold, "
       "max)"},
      {"lbfgs_memory: 20", "lbfgs_memroy: 20", 0,
       "solver.inner.lbfgs_memroy: unknown key (expected max_iterations, max_time, "
       "max_evaluations, "
       "lbfgs_memory, "
       "lbfgs_rescale_on_step_change, direction, stop_criterion, cg_max_iterations, cg_tolerance, "
       "cg_damping, cg_damping_increase, cg_max_damping)"},
      {"regularization: 0.5", "regularisation: 0.5", 0,
       "learning.regularization: missing ('regularisation' on this line" + misspelt},
      {"max_iterations: 100000", "max_iteration: 100000", 0,
       "learning.solver.inner.max_iteration: unknown key (expected max_iterations, max_time, "
       "max_evaluations, "
       "lbfgs_memory, lbfgs_rescale_on_step_change, direction, stop_criterion, "
       "cg_max_iterations, cg_tolerance, cg_damping, cg_damping_increase, cg_max_damping)"},
      {"weight: lane}", "weight: lame}", 0,
       "vehicles[0].costs[0].weight: expected a number or the name of a parameter of 'red'"},
  });
}

TEST(ScenarioReader, NumbersAreCheckedNotTruncated) {
  expect_errors({
      {"max_iterations: 25", "max_iterations: 2.5", 0,
       "solver.max_iterations: 2.5 is not an integer"},
      {"max_iterations: 25", "max_iterations: 1e12", 0,
       "solver.max_iterations: 1e12 is out of range [0, 1000000]"},
      {"lbfgs_memory: 20", "lbfgs_memory: 1e9", 0,
       "solver.inner.lbfgs_memory: 1e9 is out of range [1, 1000]"},
      {"horizon: 15", "horizon: '15'", 0, "horizon: expected an integer"},
      {"horizon: 15", "horizon: 1000", 0, "horizon: 1000 is out of range [1, 100]"},
      {"[0.0, 0.0, 0.0, 5.0]", "[0.0, .nan, 0.0, 5.0]", 0,
       "vehicles[1].initial_state[1]: expected a number, got '.nan'"},
      {"tolerance: 1.0e-3", "tolerance: -1", 0,
       "solver.tolerance: -1 is out of range [1e-14, 1e+06]"},
      {"observations: 1 ", "observations: 0 ", 0,
       "learning.observations: 0 is out of range [1, 100]"},
      {"horizon: 15", "fallback_stages: 16\nhorizon: 15", 0,
       "fallback_stages: 16 is out of range [1, 15]"},
      {"horizon: 15", "fallback_stages: 0\nhorizon: 15", 0,
       "fallback_stages: 0 is out of range [1, 15]"},
  });
}

// How long a car follows its last plan before braking: 5 stages unless the file
// says, never more than the horizon.
TEST(ScenarioReader, FallbackStagesDefaultToFiveWithinTheHorizon) {
  EXPECT_EQ(load_scenario(testing::merging_path()).game.fallback_stages, 5);
  EXPECT_EQ(parse_scenario(merging_with("horizon: 15", "horizon: 15\nfallback_stages: 15"), "f")
                .game.fallback_stages,
            15);
  EXPECT_EQ(parse_scenario(merging_with("horizon: 15", "horizon: 3"), "f").game.fallback_stages, 3);
}

TEST(ScenarioReader, PhysicallyMeaninglessValuesAreRefused) {
  expect_errors({
      {"parameters: {lane: 0.05", "parameters: {lane: -0.05", 0,
       "vehicles[0].parameters.lane: -0.05 is out of range [0, 1e+06]"},
      {"stubborn: {headway: 10.0", "stubborn: {headway: -10.0", 0,
       "vehicles[1].behaviours.stubborn.headway: -10.0 is out of range [0, 1e+06]"},
      {"other: blue, kappa: 4.0", "other: blue, weight: -1, kappa: 4.0", 0,
       "vehicles[0].costs[3].weight: -1 is out of range [0, 1e+06]"},
      {"[3.0, 3.0, 0.0, 5.0]", "[3.0, 3.0, 0.0, 5000.0]", 0,
       "vehicles[0].initial_state[3]: 5000.0 is out of range [-20, 80]"},
      {"input_upper: [2.0, 0.5]", "input_upper: [2.0, 3.0]", 0,
       "vehicles[0].input_upper[1]: 3.0 is out of range [-1.2, 1.2]"},
      {"input_lower: [-2.0]", "input_lower: [3.0]", 0,
       "vehicles[1].input_lower[0]: exceeds its upper bound"},
      {"leader: blue", "leader: yellow", 0,
       "vehicles[1].costs[0].leader: a vehicle cannot keep a headway to itself"},
      {"- [red, white]", "- [blue, white]", 0,
       "collision.pairs[4]: two obstacles: nobody can act on this pair"},
      {"- [red, blue]", "- [yellow, red]", 0, "collision.pairs[3]: the pair is listed twice"},
      {"- [yellow, blue]", "- [yellow, yellow]", 0,
       "collision.pairs[1]: a vehicle cannot collide with itself"},
      {"shape: {lr: 2.0", "shape: {lr: 0.0", 0,
       "vehicles[0].shape.lr: 0.0 is out of range [0.1, 30]"},
      {"lane_y: 0.0", "lane_y: 9.0", 0, "vehicles[0].goal.lane_y: 9.0 is out of range [-1.5, 4.5]"},
      {"lane_y: 0.0", "lane_y: 9.0", 1,
       "vehicles[0].costs[0].lane_y: 9.0 is out of range [-1.5, 4.5]"},
      {"type: lane, lane_y: 0.0}", "type: pass, vehicle: red}", 0,
       "vehicles[0].goal.vehicle: a car cannot pass itself"},
      {"lane_centres: [0.0, 3.0]", "lane_centres: [0.0, 7.0]", 0,
       "road.lane_centres[1]: 7.0 is out of range [-1.5, 4.5]"},
      {"role: human", "role: pedestrian", 0,
       "vehicles[1].role: 'pedestrian' is not one of human, autonomous or obstacle"},
      {"dynamics: double_integrator", "dynamics: hovercraft", 0,
       "vehicles[1].dynamics: 'hovercraft' is not one of kinematic_bicycle, double_integrator, "
       "constant_velocity or stationary"},
      {"- [yellow, blue]", "- [yellow, green]", 0,
       "collision.pairs[1][1]: unknown vehicle 'green'"},
      {"input_lower: [-2.0]", "input_lower: [-2.0, 1.0]", 0,
       "vehicles[1].input_lower: expected a list of 1 entries, got 2"},
      {"learned: [headway, acceleration]", "learned: [headway, headway]", 0,
       "vehicles[1].learned[1]: 'headway' is listed twice"},
      {"{type: proximity, between: [red, yellow]", "{type: proximity, between: [red, blue]", 0,
       "shared_costs[0]: a shared cost couples two players: 'blue' is an obstacle"},
      {"{type: proximity, between", "{type: lane, lane_y: 0, between", 0,
       "shared_costs[0].type: shared costs must be of type proximity"},
  });
  const int first = line_of("horizon: 15");
  EXPECT_EQ(error_of(merging_with("horizon: 15", "horizon: 15\nhorizon: 16")),
            "merging.yaml:" + std::to_string(first + 1) + ": horizon: given twice (first at line " +
                std::to_string(first) + ")");
}

// The work limits of the deterministic mode (solver[.inner].max_evaluations and
// learning.solver[.inner].max_evaluations); unlimited when absent.
TEST(ScenarioReader, WorkLimitsAreReadNextToTheTimeCaps) {
  const Scenario s = load_scenario(testing::merging_path());
  EXPECT_EQ(s.solver.max_evaluations, 9000);
  EXPECT_EQ(s.solver.inner.max_evaluations, 9000);
  ASSERT_TRUE(s.learning.has_value());
  EXPECT_EQ(s.learning->solver.max_evaluations, 3700);
  EXPECT_EQ(s.learning->solver.inner.max_evaluations, 3700);
  const Scenario unlimited =
      parse_scenario(merging_with("max_evaluations: 9000          #", "#"), "unlimited");
  EXPECT_EQ(unlimited.solver.max_evaluations, std::numeric_limits<int>::max());
  expect_errors({
      {"max_evaluations: 9000", "max_evaluations: 0", 0,
       "solver.max_evaluations: 0 is out of range [1, 2147483647]"},
      {"max_evaluations: 3700", "max_evaluations: 2.5", 0,
       "learning.solver.max_evaluations: 2.5 is not an integer"},
  });
}

TEST(ScenarioReader, FilesAreReadWithASizeLimit) {
  try {
    load_scenario("/dev/zero");
    FAIL() << "accepted /dev/zero";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero:0: (file): longer than the limit"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_scenario("no/such/file.yaml"), config::ConfigError);
  EXPECT_NE(error_of("vehicles: [").find("merging.yaml:1: (yaml): not valid YAML"),
            std::string::npos);
}

}  // namespace
}  // namespace gpgstack::scenario
