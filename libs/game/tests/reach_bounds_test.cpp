// Which pairs can interact (reach_bounds.hpp): the box of a player must hold its
// rectangle under any inputs within their bounds, so the boxes are checked
// against random rollouts (inputs drawn from the bounds, held over RK4 steps as
// in the game); a double integrator slides along its heading, a bicycle goes
// anywhere within its reach; and on the merging scene the evaluator drops the
// pairs that cannot come within the margins: yellow (on its lane, heading 0) and
// the white car parked in the other lane always, red and white while red is
// more than its 3 s reach (26 m with its rectangle) behind white.
#include "gpgstack/game/reach_bounds.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/geometry.hpp"
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace gpgstack::game {
namespace {

Vehicle bicycle() {
  Vehicle v;
  v.name = "car";
  v.role = VehicleRole::Autonomous;
  v.dynamics = DynamicsModel::KinematicBicycle;
  v.shape = {2.0, 2.0, 2.0};
  v.input_lower = {-2.0, -0.5};
  v.input_upper = {2.0, 0.5};
  return v;
}

Vehicle double_integrator() {
  Vehicle v = bicycle();
  v.dynamics = DynamicsModel::DoubleIntegrator;
  v.input_lower = {-2.0};
  v.input_upper = {2.0};
  return v;
}

bool holds(const ReachBox& box, const Vehicle& v, const Eigen::Vector4d& x) {
  for (const Point<double>& c : corners(x[0], x[1], x[2], v.shape))
    if (c.x() < box.x_lo - 1e-9 || c.x() > box.x_hi + 1e-9 || c.y() < box.y_lo - 1e-9 ||
        c.y() > box.y_hi + 1e-9)
      return false;
  return true;
}

// Random piecewise-constant inputs (extremes more often: they reach farthest).
void expect_rollouts_inside(const Vehicle& v, const Eigen::Vector4d& x0, double ts, int steps) {
  const ReachBox box = reachable_box(v, x0, ts * steps);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int run = 0; run < 300; ++run) {
    Eigen::Vector4d x = x0;
    for (int k = 0; k < steps; ++k) {
      double u[2] = {0.0, 0.0};
      for (std::size_t i = 0; i < v.input_lower.size(); ++i) {
        const double r = unit(rng);
        const double t = r < 0.3 ? 0.0 : r > 0.7 ? 1.0 : unit(rng);
        u[i] = v.input_lower[i] + t * (v.input_upper[i] - v.input_lower[i]);
      }
      x = rk4_step<double>(v.dynamics, v.dynamics_parameters, ts, x, u);
      ASSERT_TRUE(holds(box, v, x)) << "run " << run << ", step " << k + 1 << ": (" << x[0] << ", "
                                    << x[1] << ", " << x[2] << ") outside the box";
    }
  }
}

TEST(ReachBounds, BicycleRolloutsStayInTheirBox) {
  expect_rollouts_inside(bicycle(), {3.0, 3.0, 0.0, 5.0}, 0.2, 15);
  expect_rollouts_inside(bicycle(), {0.0, 0.0, 2.0, -1.0}, 0.2, 15);
}

TEST(ReachBounds, DoubleIntegratorRolloutsStayInTheirBox) {
  expect_rollouts_inside(double_integrator(), {0.0, 0.0, 0.0, 5.0}, 0.2, 15);
  expect_rollouts_inside(double_integrator(), {1.0, 2.0, 0.7, 0.0}, 0.2, 15);
}

TEST(ReachBounds, DoubleIntegratorSlidesAlongItsHeading) {
  // Heading 0, 5 m/s, ±2 m/s² for 3 s: the reference point within 15 + 9 m
  // either way, the rectangle's 1 m half width across.
  const ReachBox box = reachable_box(double_integrator(), {0.0, 0.0, 0.0, 5.0}, 3.0);
  EXPECT_NEAR(box.x_lo, -24.0 - 2.0, 1e-9);
  EXPECT_NEAR(box.x_hi, 24.0 + 2.0, 1e-9);
  EXPECT_NEAR(box.y_lo, -1.0, 1e-9);
  EXPECT_NEAR(box.y_hi, 1.0, 1e-9);
}

TEST(ReachBounds, BoxDistance) {
  const ReachBox a{0.0, 1.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(box_distance(a, {0.5, 2.0, 0.5, 2.0}), 0.0);  // overlapping
  EXPECT_DOUBLE_EQ(box_distance(a, {3.0, 4.0, 0.0, 1.0}), 2.0);  // side by side
  EXPECT_DOUBLE_EQ(box_distance(a, {4.0, 5.0, 5.0, 6.0}), 5.0);  // corner to corner: 3-4-5
  ReachBox grown = ReachBox::empty();
  include_pose(grown, bicycle(), 10.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(grown.x_lo, 8.0);
  EXPECT_DOUBLE_EQ(grown.x_hi, 12.0);
  EXPECT_DOUBLE_EQ(grown.y_lo, -1.0);
  EXPECT_DOUBLE_EQ(grown.y_hi, 1.0);
}

// "red-white"-style names of the pairs the evaluator keeps.
std::vector<std::string> interacting_pairs(const GpgProblem& problem) {
  const GameDefinition& def = problem.definition();
  std::vector<std::string> out;
  for (std::size_t q = 0; q < def.collision_pairs.size(); ++q)
    if (problem.evaluator().pair_interacts(static_cast<int>(q)))
      out.push_back(def.vehicles[def.collision_pairs[q][0]].name + "-" +
                    def.vehicles[def.collision_pairs[q][1]].name);
  return out;
}

TEST(ReachBounds, MergingDropsThePairsThatCannotMeet) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  GpgProblem problem(s.game);
  problem.set_initial_states(s.initial_states);  // red at x = 3, white at 45
  using Names = std::vector<std::string>;
  EXPECT_EQ(interacting_pairs(problem), (Names{"red-yellow", "yellow-blue", "red-blue"}));
  std::vector<Eigen::Vector4d> later = s.initial_states;
  later[0][0] = 30.0;  // red 15 m behind white
  problem.set_initial_states(later);
  EXPECT_EQ(interacting_pairs(problem),
            (Names{"red-yellow", "yellow-blue", "red-blue", "red-white"}));

  // A dropped pair's constraints are zero whatever the inputs and separators.
  const solver::Vec u = solver::Vec::Random(problem.dimensions().n);
  solver::Vec h(problem.dimensions().p);
  problem.eval_h(u, h);
  const GameLayout& layout = problem.layout();
  const GameDefinition& def = problem.definition();
  int dropped = 0;
  for (std::size_t q = 0; q < def.collision_pairs.size(); ++q) {
    if (problem.evaluator().pair_interacts(static_cast<int>(q))) continue;
    ++dropped;
    for (int k = 0; k < layout.horizon; ++k)
      for (int j = 0; j < layout.constraints_per_pair; ++j)
        EXPECT_EQ(h[layout.collision_index(k, static_cast<int>(q)) + j], 0.0);
  }
  EXPECT_EQ(dropped, 1);
}

}  // namespace
}  // namespace gpgstack::game
