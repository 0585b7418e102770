// The planner's work without DDS: solving from world-state messages, applying
// estimates, the car's decisions on them and the deadline's solve thread. (The
// fallback sequence itself is car::Contingency's, tested with it.)
#include "planner_core.hpp"
#include "publish_margin.hpp"
#include "solve_worker.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/simulation/closed_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace gpgstack::planner {
namespace {

scenario::Scenario merging() { return scenario::load_scenario(scenario::testing::merging_path()); }

messages::WorldState world(const scenario::Scenario& s, std::uint64_t cycle = 0) {
  conversions::GameState state{
      s.initial_states,
      std::vector<Eigen::Vector2d>(s.initial_states.size(), Eigen::Vector2d::Zero())};
  return conversions::to_world_state(s.game, state, cycle, 1'000'000'000);
}

SolveJob job(const scenario::Scenario& s, std::uint64_t cycle) {
  const messages::WorldState w = world(s, cycle);
  SolveJob j;
  j.cycle = cycle;
  j.world_stamp_ns = w.stamp_ns;
  j.state = conversions::from_world_state(s.game, w);
  j.budget = std::chrono::milliseconds(150);
  return j;
}

// With the exact collision model the planner's car checks its plans, as the
// one-process closed loop does: the merging scene's first plan passes the check;
// from a state where red cannot keep from blue any plan is refused, in both limit
// modes, with the pair and distance in the reason and a fallback to publish.
TEST(PlannerCore, TheExactModelsPlansPassTheCheckOrAreRefused) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  for (const solver::LimitMode limits :
       {solver::LimitMode::Deterministic, solver::LimitMode::Realtime}) {
    PlannerCore core(s, 0, "courteous", limits);
    EXPECT_EQ(core.car().options().acceptance, car::PlanAcceptance::Checked);
    const car::CarDecision& first = core.car().decide(core.solve(world(s), std::nullopt));
    EXPECT_EQ(first.outcome, car::PlanOutcome::Applied);
    conversions::GameState doomed{
        s.initial_states,
        std::vector<Eigen::Vector2d>(s.initial_states.size(), Eigen::Vector2d::Zero())};
    doomed.states[2] = {20.0, 0.0, 0.0, 5.0};   // blue
    doomed.states[0] = {15.0, 0.0, 0.0, 15.0};  // red, 1 m behind it and 10 m/s faster
    const messages::WorldState w = conversions::to_world_state(s.game, doomed, 1, 1'200'000'000);
    const car::SolvedPlan& solved = core.solve(w, std::nullopt);
    const car::CarDecision& refused = core.car().decide(solved);
    EXPECT_NE(refused.outcome, car::PlanOutcome::Applied);
    EXPECT_EQ(refused.plan->cycle, 1u);
    // The reason names the pair that comes too close (red and blue, or red and
    // yellow when the plan swerves from blue into the lower lane).
    const std::string reason = core.car().describe_refusal(refused, solved);
    EXPECT_NE(reason.find("red and "), std::string::npos) << reason;
    EXPECT_NE(reason.find("independent check"), std::string::npos) << reason;
  }
}

// With the product form, a deterministic run applies every plan (the paper's
// protocol, as the one-process reference); a car on a deadline converged ones.
TEST(PlannerCore, TheProductFormsAcceptanceFollowsTheLimitMode) {
  const scenario::Scenario s = merging();
  EXPECT_EQ(service_acceptance(s.game, solver::LimitMode::Deterministic),
            car::PlanAcceptance::Always);
  EXPECT_EQ(service_acceptance(s.game, solver::LimitMode::Realtime),
            car::PlanAcceptance::Converged);
}

TEST(PlannerCore, NamesTheAutonomousVehiclesWhenGivenAnother) {
  const scenario::Scenario s = merging();
  EXPECT_EQ(s.autonomous_player("red"), 0);
  EXPECT_EQ(s.autonomous_player("0"), 0);
  try {
    s.autonomous_player("yellow");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'red' (0)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.autonomous_player("17"), std::invalid_argument);
}

TEST(PlannerCore, ASolvedPlanIsTheInProcessPlannersPlan) {
  const scenario::Scenario s =
      simulation::with_limit_mode(merging(), solver::LimitMode::Deterministic);
  PlannerCore core(s, 0, "courteous", solver::LimitMode::Deterministic);
  const car::SolvedPlan& out = core.solve(world(s, 3), std::nullopt);
  EXPECT_TRUE(out.finite);
  const messages::Plan& plan = out.plan;
  EXPECT_EQ(plan.cycle, 3u);
  EXPECT_EQ(plan.world_stamp_ns, 1'000'000'000);
  EXPECT_EQ(plan.status, messages::PlanStatus::Solved);
  messages::Plan stamped = plan;
  stamped.stamp_ns = 1;
  EXPECT_EQ(messages::validate(stamped), "");
  planning::GpgPlannerOptions o;
  o.solver = s.solver;
  planning::GpgPlanner reference(s.game, s.with_human_behaviour("courteous"), o);
  reference.plan(s.initial_states);
  EXPECT_EQ(conversions::first_input(plan), reference.first_input(0));
}

TEST(PlannerCore, RefusesAWorldStateThatIsNotTheGames) {
  const scenario::Scenario s = merging();
  PlannerCore core(s, 0, "courteous", solver::LimitMode::Deterministic);
  messages::WorldState w = world(s);
  w.vehicles[1].px = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(core.solve(w, std::nullopt), std::invalid_argument);
  w = world(s);
  w.vehicles[2].id = 9;
  EXPECT_THROW(core.solve(w, std::nullopt), std::invalid_argument);
}

TEST(PlannerCore, AppliesEstimatesAndKeepsTheBeliefsWhenTheyAreRefused) {
  const scenario::Scenario s = merging();
  PlannerCore core(s, 0, "courteous", solver::LimitMode::Deterministic);
  const std::vector<double> stubborn = s.with_human_behaviour("stubborn");
  messages::ParameterEstimates e;
  e.estimates.push_back({1, {}, {}});
  for (std::size_t j = 0; j < s.game.parameters.size(); ++j)
    if (s.game.parameters[j].vehicle == 1) e.estimates[0].parameters.push_back(stubborn[j]);
  core.apply_estimates(e);
  EXPECT_EQ(core.parameters(), stubborn);
  e.estimates[0].parameters.push_back(1.0);
  EXPECT_THROW(core.apply_estimates(e), std::invalid_argument);
  EXPECT_EQ(core.parameters(), stubborn);
}

TEST(PlannerCore, EveryPlanSaysWhereEachPlayersParametersCameFromAndTheirAge) {
  const scenario::Scenario s = scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) +
                                                       "/scenarios/merging-two-autonomous.yaml");
  const int red = s.game.vehicle_index("red"), yellow = s.game.vehicle_index("yellow"),
            green = s.game.vehicle_index("green");
  PlannerCore core(s, red, "courteous", solver::LimitMode::Deterministic, "assertive", 0);
  // Before anything is shared: yellow as red believes it without sharing.
  const int headway = s.game.parameter_index(yellow, "headway");
  EXPECT_EQ(core.parameters()[static_cast<std::size_t>(headway)], 10.0);
  const messages::WorldState w = conversions::to_world_state(
      s.game,
      {s.initial_states,
       std::vector<Eigen::Vector2d>(s.initial_states.size(), Eigen::Vector2d::Zero())},
      0, 2'000'000'000);
  const car::SolvedPlan* last = nullptr;
  auto source_of = [&](int v) {
    for (const messages::PredictedTrajectory& p : last->plan.predictions)
      if (p.vehicle_id == v) return std::pair{p.parameter_source, p.parameter_age_s};
    return std::pair{messages::ParameterSource::ScenarioDefault, -1.0};
  };
  last = &core.solve(w, std::nullopt);
  EXPECT_EQ(source_of(red).first, messages::ParameterSource::OwnConfig);
  EXPECT_DOUBLE_EQ(source_of(red).second, 2.0);  // loaded at 0, the state is stamped 2 s
  EXPECT_EQ(source_of(yellow).first, messages::ParameterSource::ScenarioDefault);
  EXPECT_EQ(source_of(green).first, messages::ParameterSource::ScenarioDefault);
  // Yellow shares its values (sent at 1.5 s), green is estimated (at 1.9 s).
  messages::VehicleParameters y =
      sharing::own_parameters(s.game, yellow, s.game.parameter_values());
  y.stamp_ns = 1'500'000'000;
  y.valid_until_ns = 3'500'000'000;
  core.set_shared({y}, 1);
  messages::ParameterEstimates e;
  e.estimator_id = red;
  e.stamp_ns = 1'900'000'000;
  conversions::fill_estimates(s.game, core.parameters(), s.learning->problem.learned, e);
  core.apply_estimates(e);
  EXPECT_EQ(core.parameters()[static_cast<std::size_t>(headway)], 0.02);  // yellow's own
  last = &core.solve(w, std::nullopt);
  EXPECT_EQ(source_of(yellow).first, messages::ParameterSource::Shared);
  EXPECT_DOUBLE_EQ(source_of(yellow).second, 0.5);
  EXPECT_EQ(source_of(green).first, messages::ParameterSource::Learned);
  EXPECT_NEAR(source_of(green).second, 0.1, 1e-12);
  messages::Plan stamped = last->plan;
  stamped.stamp_ns = 1;
  EXPECT_EQ(messages::validate(stamped), "");
}

TEST(PublishMargin, OneBlockedWriteShortensTheNextSolvesOnlyAndIsCapped) {
  using std::chrono::milliseconds;
  PublishMargin m(milliseconds(10), milliseconds(200));
  EXPECT_EQ(m.margin(), milliseconds(10));
  m.observe(milliseconds(2));
  EXPECT_EQ(m.margin(), milliseconds(10));  // twice 2 ms is less than configured
  m.observe(milliseconds(101));             // a write that blocked
  EXPECT_EQ(m.margin(), milliseconds(50));  // twice that, but a quarter of the deadline at most
  m.observe(milliseconds(20));
  EXPECT_EQ(m.margin(), milliseconds(50));
  for (std::size_t i = 0; i < PublishMargin::kWindow - 1; ++i) m.observe(milliseconds(1));
  EXPECT_EQ(m.margin(), milliseconds(40));  // the 101 ms write has left the window
  m.observe(milliseconds(1));
  EXPECT_EQ(m.margin(), milliseconds(10));
}

TEST(SolveWorker, ALateSolveIsNotReadyAtTheDeadlineAndTheNextJobStillRuns) {
  const scenario::Scenario s = merging();
  PlannerCore core(s, 0, "courteous", solver::LimitMode::Realtime);
  SolveWorker worker(core, InjectedDelay{std::chrono::milliseconds(300), 5});
  SolveResult result;
  auto now = [] { return std::chrono::steady_clock::now(); };
  SolveJob j;
  const auto submit = [&](std::uint64_t cycle) {
    j = job(s, cycle);
    worker.submit(j);  // j comes back with a spare job's storage
  };
  submit(3);
  ASSERT_TRUE(worker.wait(3, now() + std::chrono::seconds(5), result));
  EXPECT_FALSE(result.injected);
  submit(4);  // (4+1) % 5 == 0
  EXPECT_FALSE(worker.wait(4, now() + std::chrono::milliseconds(200), result));
  submit(5);
  ASSERT_TRUE(worker.wait(5, now() + std::chrono::seconds(5), result));
  EXPECT_EQ(result.cycle, 5u);
  EXPECT_FALSE(result.injected);
}

}  // namespace
}  // namespace gpgstack::planner
