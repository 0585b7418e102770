// The car's controller applies nothing the car could not do or its planner could
// not have meant now: forged-but-valid plans (a cycle of 10^12, a = 1e300, a
// replayed stamp, another horizon) are refused and counted, and the car goes on
// with the plan it holds.
#include "plan_follower.hpp"

#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/planning/safe_stop.hpp"
#include "gpgstack/scenario/scenario.hpp"

#include <gtest/gtest.h>

using namespace gpgstack;
using perception::PlanFollower;
using perception::PlanRefusal;

namespace {

constexpr std::int64_t kNow = 1'700'000'000'000'000'000;
constexpr std::int64_t kSecond = 1'000'000'000;

class PlanFollowerTest : public ::testing::Test {
 protected:
  const scenario::Scenario scene =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  const int red = 0;

  messages::Plan plan(std::uint64_t cycle, double accel) const {
    messages::Plan p;
    p.vehicle_id = red;
    p.cycle = cycle;
    p.stamp_ns = kNow;
    p.world_stamp_ns = kNow - 10'000'000;
    p.status = messages::PlanStatus::Solved;
    p.horizon = scene.game.horizon;
    p.step_time = scene.game.ts;
    p.inputs.assign(2 * static_cast<std::size_t>(p.horizon), 0.0);
    for (std::size_t k = 0; k < p.inputs.size(); k += 2) p.inputs[k] = accel;
    return p;
  }
  const Eigen::Vector4d x{3.0, 3.0, 0.0, 5.0};

  /// A plan that changes lane to the right (steering −0.12 rad for 5 stages,
  /// then +0.12), with red's own prediction, from x.
  messages::Plan lane_change(std::uint64_t cycle) const {
    messages::Plan p = plan(cycle, 0.0);
    const game::Vehicle& car = scene.game.vehicles[red];
    messages::PredictedTrajectory own;
    own.vehicle_id = red;
    Eigen::Vector4d s = x;
    for (int k = 0; k <= p.horizon; ++k) {
      for (int i = 0; i < 4; ++i) own.states.push_back(s[i]);
      if (k == p.horizon) break;
      p.inputs[2 * k + 1] = k < 5 ? -0.12 : 0.12;
      s = game::rk4_step<double>(car.dynamics, car.dynamics_parameters, p.step_time, s,
                                 &p.inputs[2 * k]);
    }
    p.predictions.push_back(own);
    return p;
  }
};

}  // namespace

TEST_F(PlanFollowerTest, AppliesAPlanOfTheCurrentCycle) {
  PlanFollower f(scene.game, red);
  EXPECT_EQ(f.receive(plan(4, 0.5), 4, kNow), PlanRefusal::None);
  EXPECT_EQ(f.input(4, x)[0], 0.5);
  EXPECT_EQ(f.counters().refused(), 0u);
}

TEST_F(PlanFollowerTest, EveryInputIsCountedByWhereItCameFromFallbackPlansToo) {
  // Before, the first stage of a plan the planner marked as its fallback counted
  // as an ordinary plan, and the run table printed "inputs applied from
  // fallbacks: 0" for a run with 4 shifted plans and 3 safe stops.
  PlanFollower f(scene.game, red);
  ASSERT_EQ(f.receive(plan(4, 0.5), 4, kNow), PlanRefusal::None);
  (void)f.input(4, x);
  messages::Plan shifted = plan(5, 0.25);
  shifted.status = messages::PlanStatus::FallbackShifted;
  ASSERT_EQ(f.receive(shifted, 5, kNow), PlanRefusal::None);
  (void)f.input(5, x);
  (void)f.input(6, x);  // no plan for 6: the held plan's next stage
  const perception::FollowerCounters& c = f.counters();
  EXPECT_EQ(c.from_plan, 2u);
  EXPECT_EQ(c.from_fallback_plan, 1u);
  EXPECT_EQ(c.from_shifted_plan, 1u);
  EXPECT_EQ(c.fallback_plans, 1u);
  EXPECT_EQ(c.safe_stops, 0u);
}

TEST_F(PlanFollowerTest, APlanFarInTheFutureIsRefusedAndDoesNotLockOutLaterPlans) {
  PlanFollower f(scene.game, red);
  ASSERT_EQ(f.receive(plan(4, 0.5), 4, kNow), PlanRefusal::None);
  EXPECT_EQ(f.receive(plan(1'000'000'000'000, 2.0), 4, kNow), PlanRefusal::Cycle);
  EXPECT_EQ(f.counters().refused_cycle, 1u);
  // The next real plan is applied (before the fix every later plan was "older").
  EXPECT_EQ(f.receive(plan(5, 0.25), 5, kNow), PlanRefusal::None);
  EXPECT_EQ(f.input(5, x)[0], 0.25);
  EXPECT_EQ(f.last_source(), car::PlanOutcome::Applied);
}

TEST_F(PlanFollowerTest, TheNextCycleIsAcceptedAndALatePlanWhileItsStagesLast) {
  PlanFollower f(scene.game, red);
  // The planner's safe stop for a missing state is for the next cycle.
  EXPECT_EQ(f.receive(plan(5, -1.0), 4, kNow), PlanRefusal::None);
  EXPECT_EQ(f.receive(plan(6, -1.0), 4, kNow), PlanRefusal::Cycle);
  // A plan one cycle late still has stages to apply; one older than
  // fallback_stages has none.
  PlanFollower g(scene.game, red);
  EXPECT_EQ(g.receive(plan(9, 0.5), 10, kNow), PlanRefusal::None);
  const auto stages = static_cast<std::uint64_t>(scene.game.fallback_stages);
  EXPECT_EQ(g.receive(plan(10 - stages, 0.5), 10, kNow), PlanRefusal::Cycle);
}

TEST_F(PlanFollowerTest, InputsOutsideTheCarsBoundsAreRefused) {
  PlanFollower f(scene.game, red);
  ASSERT_EQ(f.receive(plan(4, 0.5), 4, kNow), PlanRefusal::None);
  EXPECT_EQ(f.receive(plan(4, 1e300), 4, kNow), PlanRefusal::OutOfBounds);
  const double a_max = scene.game.vehicles[red].input_upper[0];
  EXPECT_EQ(f.receive(plan(4, a_max + 1e-3), 4, kNow), PlanRefusal::OutOfBounds);
  messages::Plan steer = plan(4, 0.0);
  steer.inputs[1] = scene.game.vehicles[red].input_lower[1] - 0.1;
  EXPECT_EQ(f.receive(steer, 4, kNow), PlanRefusal::OutOfBounds);
  EXPECT_EQ(f.counters().refused_out_of_bounds, 3u);
  EXPECT_EQ(f.input(4, x)[0], 0.5);  // the plan held
  // At the bound itself: accepted.
  EXPECT_EQ(f.receive(plan(4, a_max), 4, kNow), PlanRefusal::None);
}

TEST_F(PlanFollowerTest, AStampOffThisClockIsRefused) {
  PlanFollower f(scene.game, red);
  messages::Plan old = plan(4, 0.5);
  old.stamp_ns = kNow - 3600 * kSecond;
  EXPECT_EQ(f.receive(old, 4, kNow), PlanRefusal::Stamp);
  messages::Plan ahead = plan(4, 0.5);
  ahead.stamp_ns = kNow + 2 * kSecond;
  EXPECT_EQ(f.receive(ahead, 4, kNow), PlanRefusal::Stamp);
  EXPECT_EQ(f.counters().refused_stamp, 2u);
  EXPECT_FALSE(f.has_plan_for(4));
  EXPECT_EQ(f.last_source(), car::PlanOutcome::Applied);
  f.input(4, x);
  EXPECT_EQ(f.last_source(), car::PlanOutcome::SafeStop);
}

TEST_F(PlanFollowerTest, APlanOfAnotherShapeIsRefused) {
  PlanFollower f(scene.game, red);
  messages::Plan shorter = plan(4, 0.5);
  shorter.horizon = scene.game.horizon - 1;
  shorter.inputs.resize(2 * static_cast<std::size_t>(shorter.horizon));
  EXPECT_EQ(f.receive(shorter, 4, kNow), PlanRefusal::Shape);
  messages::Plan step = plan(4, 0.5);
  step.step_time = 2 * scene.game.ts;
  EXPECT_EQ(f.receive(step, 4, kNow), PlanRefusal::Shape);
  EXPECT_EQ(f.counters().refused_shape, 2u);
}

// Without newer plans the car applies fallback_stages stages and then brakes along
// the plan's path (the contingency the check held the plan to): it keeps the
// plan's steering, where the safe stop would steer back to the lane heading.
TEST_F(PlanFollowerTest, AfterItsStagesTheCarBrakesAlongThePlansPath) {
  PlanFollower f(scene.game, red);
  const messages::Plan p = lane_change(20);
  ASSERT_EQ(f.receive(p, 20, kNow), PlanRefusal::None);
  const int stages = scene.game.fallback_stages;
  ASSERT_EQ(stages, 5);
  const game::Vehicle& car = scene.game.vehicles[red];
  Eigen::Vector4d s = x;
  for (int k = 0; k < stages; ++k) {
    const Eigen::Vector2d u = f.input(20 + static_cast<std::uint64_t>(k), s);
    EXPECT_EQ(u[1], p.inputs[2 * k + 1]);
    s = game::rk4_step<double>(car.dynamics, car.dynamics_parameters, scene.game.ts, s, u.data());
  }
  const Eigen::Vector2d braking = f.input(20 + static_cast<std::uint64_t>(stages), s);
  EXPECT_EQ(f.last_source(), car::PlanOutcome::SafeStop);
  EXPECT_LT(braking[0], 0.0);
  // The plan steers left from stage 5 on; the safe stop would steer by −ψ (ψ < 0
  // here: also left, but by how far the car is turned, not as the plan does).
  EXPECT_NEAR(braking[1], 0.12, 1e-9);
  EXPECT_NE(braking[1], gpgstack::planning::safe_stop_input(car, scene.game.ts, s, {})[1]);
  EXPECT_EQ(f.counters().safe_stops, 1u);
}
