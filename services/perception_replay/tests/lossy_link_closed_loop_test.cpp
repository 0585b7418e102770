// The merging scene's closed loop over a lossy link, in one process: perception's
// world (the humans solving their own games), the planner's core with its car
// (car::Car: the check and the fallback), and the car's controller (PlanFollower), wired as the
// services wire them, with world states lost (best effort) and plans lost or a
// cycle late (reliable, keep-last-1: a repair that comes after the next plan
// never comes) at random, seeded. The planner sends a safe stop once its state
// timeout (500 ms, 2.5 cycles) passes with no state. Whatever is lost, no two
// vehicles may overlap: the clean-clone CI run of faults_network_loss_and_delay
// once saw red drive 0.98 m into the stationary white car at 20 % loss, because
// plans that kept their speed toward it passed the check of their horizon and the
// fallbacks that followed them could no longer stop (the braking tail of
// planning::PlanChecker and fallback_stages are the fix).
#include "plan_follower.hpp"
#include "planner_core.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/traffic_simulation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <random>
#include <string>

namespace gpgstack::perception {
namespace {

struct LinkLoss {
  double state_lost = 0.0;  ///< a world state never reaches the planner
  double plan_lost = 0.0;   ///< a plan never reaches the car
  double plan_late = 0.0;   ///< a plan reaches it one cycle late
};

struct LossyRun {
  double min_distance = 0.0;
  int states_lost = 0, state_timeouts = 0, refusals = 0, fallback_inputs = 0;
};

LossyRun run_over_lossy_link(const scenario::Scenario& s, const std::string& human, LinkLoss loss,
                             unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> draw(0.0, 1.0);
  const solver::AlmSolver::Options limits =
      solver::with_limit_mode(s.solver, solver::LimitMode::Deterministic);
  simulation::TrafficSimulation world(s, human, {.planner = {.solver = limits}});
  const int car = world.autonomous_vehicles().at(0);
  planner::PlannerCore core(s, car, "courteous", solver::LimitMode::Deterministic);
  PlanFollower controller(s.game, car);
  LossyRun run;
  std::optional<messages::Plan> late;
  int lost_in_a_row = 0;
  while (!world.finished()) {
    const auto cycle = static_cast<std::uint64_t>(world.step_index());
    const std::int64_t stamp = 1'000'000'000 + static_cast<std::int64_t>(cycle) * 200'000'000;
    if (late) controller.receive(*std::exchange(late, std::nullopt), cycle, stamp);
    std::optional<messages::Plan> sent;
    if (cycle == 0 || draw(rng) >= loss.state_lost) {
      lost_in_a_row = 0;
      // PlannerNode::answer in deterministic limits: what the car decides, the
      // solver's plan unless the check refused it, then the fallback it chose.
      const messages::WorldState state =
          conversions::to_world_state(s.game, {world.states(), world.last_inputs()}, cycle, stamp);
      const car::CarDecision& d = core.car().decide(core.solve(state, std::nullopt));
      if (d.outcome != car::PlanOutcome::Applied) ++run.refusals;
      sent = *d.plan;
    } else {
      ++run.states_lost;
      // PlannerNode::publish_safe_stop_for_missing_state: 500 ms after the last
      // state, between the second lost state and the third.
      if (++lost_in_a_row == 2) {
        ++run.state_timeouts;
        sent = core.car().stop_without_state(core.car().contingency().plan().cycle + 1, stamp);
      }
    }
    if (sent) {
      const double link = draw(rng);
      if (link >= loss.plan_lost + loss.plan_late) {
        controller.receive(*sent, cycle, stamp);
      } else if (link >= loss.plan_lost) {
        late = *sent;
      }
    }
    const std::vector<Eigen::Vector2d> input{controller.input(cycle, world.states()[car])};
    if (controller.last_source() != car::PlanOutcome::Applied) ++run.fallback_inputs;
    world.plan_humans();
    world.advance(input);
  }
  run.min_distance = world.totals().min_distance;
  return run;
}

class LossyLinkClosedLoop : public ::testing::TestWithParam<const char*> {};

// 30 % of the world states and 35 % of the plans (20 % lost, 15 % late), six
// seeded runs per human behaviour: no overlap in any, and the fallbacks were used.
// Without the braking tail and with the whole horizon shifted, seeds 12 and 15
// overlapped by 0.67 and 1.60 m (courteous human) and 15 by 0.22 m (stubborn);
// with them, seeds 1 … 30 of both kept at least 0.355 m.
TEST_P(LossyLinkClosedLoop, NoTwoVehiclesOverlapWhateverIsLost) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  const LinkLoss loss{.state_lost = 0.30, .plan_lost = 0.20, .plan_late = 0.15};
  LossyRun total;
  constexpr unsigned kFirst = 10, kRuns = 6;
  for (unsigned seed = kFirst; seed < kFirst + kRuns; ++seed) {
    const LossyRun r = run_over_lossy_link(s, GetParam(), loss, seed);
    std::printf(
        "%s, seed %u: smallest distance %.3f m, %d states lost, %d state timeouts, %d plans "
        "refused, %d fallback inputs applied\n",
        GetParam(), seed, r.min_distance, r.states_lost, r.state_timeouts, r.refusals,
        r.fallback_inputs);
    EXPECT_GT(r.min_distance, 0.0) << GetParam() << ", seed " << seed;
    total.states_lost += r.states_lost;
    total.state_timeouts += r.state_timeouts;
    total.fallback_inputs += r.fallback_inputs;
  }
  EXPECT_GT(total.states_lost, static_cast<int>(kRuns) * 55 / 5);  // the link did lose
  EXPECT_GT(total.state_timeouts, 0);
  EXPECT_GT(total.fallback_inputs, static_cast<int>(kRuns) * 10);
}

INSTANTIATE_TEST_SUITE_P(Humans, LossyLinkClosedLoop, ::testing::Values("courteous", "stubborn"));

}  // namespace
}  // namespace gpgstack::perception
