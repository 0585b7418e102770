// Bad input reaching the services over DDS: each is refused with a counter and a
// log line, and the service goes on answering good input; never a crash or a hang.
// The nodes run in this process on Cyclone DDS, the test's own endpoints on Fast
// DDS, so every message crosses the wire (and the vendors) as between processes.
// Malformed samples (NaN, lengths beyond the bounds, overlong strings) never get
// this far: the transport refuses them at the edge (transport_edge_test).
#include "learner_node.hpp"
#include "perception_node.hpp"
#include "planner_node.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/records/record_file.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/clock.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/qos.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <sstream>
#include <thread>

namespace gpgstack {
namespace {

using namespace std::chrono_literals;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

/// A logger whose lines the test can read.
struct CapturedLog {
  std::ostringstream text;
  std::shared_ptr<spdlog::logger> logger = std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_mt>(text));
  std::string str() const { return text.str(); }
};

std::unique_ptr<transport::Participant> participant(transport::Vendor vendor, std::string name) {
  transport::ParticipantConfig config;
  config.vendor = vendor;
  config.name = std::move(name);
  return transport::Participant::create(config);
}

class ServicesBadInput : public ::testing::Test {
 protected:
  scenario::Scenario scene = scenario::load_scenario(scenario::testing::merging_path());
  std::unique_ptr<transport::Participant> node_dds =
      participant(transport::Vendor::CycloneDds, "node");
  std::unique_ptr<transport::Participant> test_dds =
      participant(transport::Vendor::FastDds, "test");
  const service::Clock& clock = service::SystemClock::instance();

  /// A solved plan of `vehicle` with zero inputs, answering `w` (the test as a planner).
  messages::Plan zero_plan(int vehicle, const messages::WorldState& w) const {
    messages::Plan p;
    p.vehicle_id = vehicle;
    p.cycle = w.cycle;
    p.world_stamp_ns = w.stamp_ns;
    p.stamp_ns = clock.stamp_now_ns();
    p.status = messages::PlanStatus::Solved;
    p.horizon = scene.game.horizon;
    p.step_time = scene.game.ts;
    p.inputs.assign(2 * static_cast<std::size_t>(p.horizon), 0.0);
    return p;
  }

  /// The topic the test writes or reads messages of type T on: red's plans and
  /// estimates (one topic per car), else the type's one topic.
  template <class T>
  static std::string topic() {
    if constexpr (std::is_same_v<T, messages::Plan> ||
                  std::is_same_v<T, messages::ParameterEstimates>)
      return transport::car_topic<T>("red");
    else
      return transport::MessageTraits<T>::default_topic;
  }
  /// The test's own writer and reader of a topic.
  template <class T>
  transport::Publisher<T> test_writer(const char* profile) {
    return test_dds->create_publisher<T>(topic<T>(), transport::qos_profile(profile));
  }
  template <class T>
  transport::Subscriber<T> test_reader(const char* profile) {
    return test_dds->create_subscriber<T>(topic<T>(), transport::qos_profile(profile));
  }

  messages::WorldState world(std::uint64_t cycle) const {
    return conversions::to_world_state(
        scene.game,
        {scene.initial_states,
         std::vector<Eigen::Vector2d>(scene.initial_states.size(), Eigen::Vector2d::Zero())},
        cycle, clock.stamp_now_ns());
  }

  /// The next plan of `cycle` on `plans`, waiting up to `timeout`.
  static std::optional<messages::Plan> plan_of(transport::Subscriber<messages::Plan>& plans,
                                               std::uint64_t cycle,
                                               std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until)
      if (auto p = plans.take(50ms); p && p->cycle == cycle) return p;
    return std::nullopt;
  }
};

TEST_F(ServicesBadInput, ThePlannerRefusesUnknownVehiclesWrongSizesAndFarStampsAndGoesOn) {
  CapturedLog log;
  planner::PlannerConfig config;  // realtime, 200 ms deadline
  planner::PlannerNode node(config, scene, *node_dds, clock, *log.logger);
  auto states = test_writer<messages::WorldState>("state");
  auto plans = test_reader<messages::Plan>("plan");
  ASSERT_TRUE(states.wait_for_matched(1, 10s));
  ASSERT_TRUE(plans.wait_for_matched(1, 10s));
  service::StopFlag stop;
  std::thread runner([&] { node.run(stop); });

  // A good state first: the planner answers it. (Best effort: sent until answered.)
  std::optional<messages::Plan> first;
  for (int i = 0; i < 50 && !first; ++i) {
    ASSERT_TRUE(states.write(world(0)));
    first = plan_of(plans, 0, 200ms);
  }
  ASSERT_TRUE(first) << log.str();
  EXPECT_EQ(first->status, messages::PlanStatus::Solved);

  messages::WorldState unknown = world(1);
  unknown.vehicles.back().id = 42;  // not a vehicle of the scenario
  messages::WorldState wrong_size = world(2);
  wrong_size.vehicles[1].length = 12.0;  // the scenario's yellow car is 4 m long
  messages::WorldState future = world(3);
  future.stamp_ns += std::chrono::nanoseconds(1h).count();
  messages::WorldState past = world(4);
  past.stamp_ns -= std::chrono::nanoseconds(1h).count();
  for (const messages::WorldState* bad : {&unknown, &wrong_size, &future, &past}) {
    ASSERT_TRUE(states.write(*bad));
    std::this_thread::sleep_for(100ms);  // one at a time: only the newest queued state counts
  }
  // A NaN state cannot even be sent: the writer refuses it, naming the field.
  messages::WorldState nan = world(5);
  nan.vehicles[0].px = std::nan("");
  const transport::WriteResult refused = states.write(nan);
  EXPECT_FALSE(refused);
  EXPECT_THAT(refused.error, HasSubstr("vehicles[0].px"));

  // The planner is still there: a good state gets its plan.
  std::optional<messages::Plan> after;
  for (int i = 0; i < 50 && !after; ++i) {
    ASSERT_TRUE(states.write(world(6)));
    after = plan_of(plans, 6, 200ms);
  }
  stop.request();
  runner.join();
  ASSERT_TRUE(after) << log.str();
  EXPECT_EQ(node.counters().invalid_states, 4u) << log.str();
  const std::string text = log.str();
  EXPECT_THAT(text, HasSubstr("refused world state of cycle 1"));
  EXPECT_THAT(text, HasSubstr("no such vehicle"));
  EXPECT_THAT(text, HasSubstr("refused world state of cycle 2"));
  EXPECT_THAT(text,
              ContainsRegex("refused world state of cycle 3: its stamp is 3[56][0-9][0-9]\\."));
  EXPECT_THAT(text,
              ContainsRegex("refused world state of cycle 4: its stamp is -3[56][0-9][0-9]\\."));
}

TEST_F(ServicesBadInput, ThePlannerRefusesAnEstimateStampedLongAgo) {
  // Before, an estimate stamped an hour ago was applied (its plans said
  // parameter_age_s 3600) until a newer one came.
  CapturedLog log;
  planner::PlannerConfig config;  // max_estimate_age 2 s
  planner::PlannerNode node(config, scene, *node_dds, clock, *log.logger);
  auto states = test_writer<messages::WorldState>("state");
  auto estimates = test_writer<messages::ParameterEstimates>("estimates");
  auto plans = test_reader<messages::Plan>("plan");
  ASSERT_TRUE(states.wait_for_matched(1, 10s));
  ASSERT_TRUE(estimates.wait_for_matched(1, 10s));
  ASSERT_TRUE(plans.wait_for_matched(1, 10s));
  service::StopFlag stop;
  std::thread runner([&] { node.run(stop); });
  const int red = scene.game.players.front(), yellow = scene.game.players.back();
  const auto estimate = [&](std::int64_t stamp_ns, int estimator) {
    messages::ParameterEstimates e;
    e.estimator_id = estimator;
    e.cycle = 0;
    e.stamp_ns = e.world_stamp_ns = stamp_ns;
    std::vector<int> learned;
    for (std::size_t j = 0; j < scene.game.parameters.size(); ++j)
      if (scene.game.parameters[j].vehicle == yellow) learned.push_back(static_cast<int>(j));
    conversions::fill_estimates(scene.game, scene.game.parameter_values(), learned, e);
    return e;
  };
  const auto yellow_of = [&](const messages::Plan& p) -> const messages::PredictedTrajectory* {
    for (const messages::PredictedTrajectory& t : p.predictions)
      if (t.vehicle_id == yellow) return &t;
    return nullptr;
  };
  const auto learned = [&](const messages::Plan& p) {
    const messages::PredictedTrajectory* t = yellow_of(p);
    return t != nullptr && t->parameter_source == messages::ParameterSource::Learned;
  };
  const auto plan_for = [&](std::uint64_t cycle) {
    std::optional<messages::Plan> p;
    for (int i = 0; i < 50 && !p; ++i) {
      EXPECT_TRUE(states.write(world(cycle)));
      p = plan_of(plans, cycle, 200ms);
    }
    return p;
  };
  // The estimates path first, both ways: with vendors mixed a writer can see its
  // reader before the reader sees the writer, and an estimate written then is
  // lost (once, in CI, the stale one below: nothing was refused). A fresh
  // estimate, written again each cycle, until a plan predicts yellow with it.
  std::uint64_t cycle = 0;
  std::optional<messages::Plan> fresh;
  for (; cycle < 20 && !(fresh && learned(*fresh)); ++cycle) {
    ASSERT_TRUE(estimates.write(estimate(clock.stamp_now_ns(), red)));
    std::this_thread::sleep_for(50ms);
    fresh = plan_for(cycle);
  }
  ASSERT_TRUE(fresh && learned(*fresh)) << log.str();
  // Then one stamped an hour ago, and a fresh one naming another estimator on
  // red's topic (only red's learner writes it): both refused, and the plans keep
  // the fresh one.
  ASSERT_TRUE(
      estimates.write(estimate(clock.stamp_now_ns() - std::chrono::nanoseconds(1h).count(), red)));
  std::this_thread::sleep_for(100ms);
  const std::optional<messages::Plan> after = plan_for(cycle++);
  ASSERT_TRUE(estimates.write(estimate(clock.stamp_now_ns(), yellow)));
  std::this_thread::sleep_for(100ms);
  const std::optional<messages::Plan> after_wrong = plan_for(cycle);
  stop.request();
  runner.join();
  ASSERT_TRUE(after) << log.str();
  ASSERT_TRUE(learned(*after));
  EXPECT_LT(yellow_of(*after)->parameter_age_s, 2.0);
  EXPECT_EQ(node.counters().estimates_refused, 1u);
  EXPECT_THAT(log.str(),
              ContainsRegex("refused an estimate of cycle 0: stamped 3600\\.[0-9]+ s ago"));
  ASSERT_TRUE(after_wrong) << log.str();
  ASSERT_TRUE(learned(*after_wrong));
  EXPECT_EQ(node.counters().estimates_wrong_sender, 1u);
  EXPECT_THAT(log.str(), HasSubstr("refused an estimate of estimator " + std::to_string(yellow) +
                                   " on this car's topic 'gpgstack/parameter_estimates/red'"));
}

TEST_F(ServicesBadInput, TheLearnerRefusesAStateOfAnotherSceneOrFarStampsAndKeepsItsEstimate) {
  CapturedLog log;
  learner::LearnerConfig config;
  learner::LearnerNode node(config, scene, *node_dds, clock, *log.logger);
  auto states = test_writer<messages::WorldState>("state");
  auto estimates = test_reader<messages::ParameterEstimates>("estimates");
  ASSERT_TRUE(states.wait_for_matched(1, 10s));
  ASSERT_TRUE(estimates.wait_for_matched(1, 10s));
  service::StopFlag stop;
  std::thread runner([&] { node.run(stop); });
  // First the link works: good states until the first estimate arrives.
  std::optional<messages::ParameterEstimates> got;
  for (int i = 0; i < 50 && !got; ++i) {
    ASSERT_TRUE(states.write(world(0)));
    got = estimates.take(200ms);
  }
  ASSERT_TRUE(got) << log.str();
  // Then a state of another scene (a vehicle missing), a few times (best effort),
  // and a good state of the next cycle: its estimate still comes.
  // Then states stamped an hour ahead and an hour behind (before, the learner
  // learned from both).
  messages::WorldState other_scene = world(1);
  other_scene.vehicles.pop_back();
  messages::WorldState future = world(3), past = world(4);
  future.stamp_ns += std::chrono::nanoseconds(1h).count();
  past.stamp_ns -= std::chrono::nanoseconds(1h).count();
  for (int i = 0; i < 3; ++i) {
    for (const messages::WorldState* w : {&other_scene, &future, &past})
      ASSERT_TRUE(states.write(*w));
    std::this_thread::sleep_for(30ms);
  }
  std::optional<messages::ParameterEstimates> next;
  for (int i = 0; i < 50 && !next; ++i) {
    ASSERT_TRUE(states.write(world(2)));
    const auto until = std::chrono::steady_clock::now() + 200ms;
    while (!next && std::chrono::steady_clock::now() < until)
      if (auto e = estimates.take(20ms); e && e->cycle == 2) next = e;
  }
  stop.request();
  runner.join();
  ASSERT_TRUE(next) << log.str();
  EXPECT_GE(node.counters().invalid_states, 3u);
  EXPECT_THAT(log.str(), HasSubstr("refused world state of cycle 1"));
  EXPECT_THAT(log.str(), HasSubstr("is missing"));
  EXPECT_THAT(log.str(),
              ContainsRegex("refused world state of cycle 3: its stamp is 3[56][0-9][0-9]\\."));
  EXPECT_THAT(log.str(),
              ContainsRegex("refused world state of cycle 4: its stamp is -3[56][0-9][0-9]\\."));
  EXPECT_EQ(node.counters().observed, 2u)
      << "only the good states of cycles 0 and 2 were learned from";
}

TEST_F(ServicesBadInput, PerceptionRefusesPlansNamingAnotherVehicleOnACarsTopic) {
  CapturedLog log;
  perception::PerceptionConfig config;
  config.steps = 3;
  config.startup_timeout = 10s;
  perception::PerceptionNode node(config, scene, *node_dds, clock, *log.logger, "", "");
  auto states = test_reader<messages::WorldState>("state");
  auto plans = test_writer<messages::Plan>("plan");
  ASSERT_TRUE(states.wait_for_matched(1, 10s));
  ASSERT_TRUE(plans.wait_for_matched(1, 10s));
  service::StopFlag stop;
  auto result = std::async(std::launch::async, [&] { return node.run(stop); });
  // The test is red's planner: it answers every state with a plan of zero inputs,
  // and sends before each, on red's topic, a plan naming vehicle 3 (only red's
  // planner writes red's topic).
  std::uint64_t answered = 0;
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (result.wait_for(0ms) != std::future_status::ready &&
         std::chrono::steady_clock::now() < until) {
    std::optional<messages::WorldState> w = states.take(50ms);
    if (!w) continue;
    messages::Plan p = zero_plan(3, *w);  // an obstacle of the scenario, not an autonomous car
    ASSERT_TRUE(plans.write(p));
    p.vehicle_id = 0;
    ASSERT_TRUE(plans.write(p));
    answered = std::max(answered, w->cycle + 1);
  }
  ASSERT_EQ(result.wait_for(5s), std::future_status::ready) << log.str();
  EXPECT_EQ(result.get(), perception::kRunCompleted) << log.str();
  EXPECT_EQ(node.counters().cycles, 3u);
  EXPECT_GE(node.counters().plans_wrong_sender, 3u);
  EXPECT_THAT(log.str(),
              HasSubstr("refused a plan of vehicle 3 on the topic of 'gpgstack/plan/red'"));
}

TEST_F(ServicesBadInput, ASecondPerceptionSourceIsCountedAndLoggedAndTheRunGoesOn) {
  // Perception a runs with the test as red's planner; b, a second source, starts
  // once the planner holds a's states. The planner's reader accepts a's alone
  // (one writer, transport::WriterTrust), a counts and logs b's states and
  // completes its run: a second source is no longer a stop of the stack.
  CapturedLog log_a, log_b;
  perception::PerceptionConfig config;  // lockstep: each waits for a planner, resending
  config.steps = 3;
  config.startup_timeout = 20s;
  auto other_dds = participant(transport::Vendor::FastDds, "second_source");
  auto states = test_reader<messages::WorldState>("state");
  auto plans = test_writer<messages::Plan>("plan");
  perception::PerceptionNode a(config, scene, *node_dds, clock, *log_a.logger, "", "");
  ASSERT_TRUE(states.wait_for_matched(1, 10s));
  ASSERT_TRUE(plans.wait_for_matched(1, 10s));
  service::StopFlag stop, stop_b;
  auto ra = std::async(std::launch::async, [&] { return a.run(stop); });
  std::unique_ptr<perception::PerceptionNode> b;
  std::future<int> rb;
  const auto until = std::chrono::steady_clock::now() + 30s;
  while (ra.wait_for(0ms) != std::future_status::ready &&
         std::chrono::steady_clock::now() < until) {
    std::optional<messages::WorldState> w = states.take(50ms);
    if (!w) continue;
    if (!b) {
      b = std::make_unique<perception::PerceptionNode>(config, scene, *other_dds, clock,
                                                       *log_b.logger, "", "");
      rb = std::async(std::launch::async, [&] { return b->run(stop_b); });
      // Answer a's first state only once b's states are on the domain.
      const auto seen = std::chrono::steady_clock::now() + 10s;
      while (states.status().foreign == 0 && std::chrono::steady_clock::now() < seen)
        std::this_thread::sleep_for(10ms);
    }
    // Each answer 100 ms late: b resends its state every 50 ms, so a's own reader
    // sees b's states while a runs (answered at once, a's 3 cycles took 15 ms and
    // once ended before b's first state reached it).
    std::this_thread::sleep_for(100ms);
    ASSERT_TRUE(plans.write(zero_plan(0, *w)));
  }
  ASSERT_EQ(ra.wait_for(5s), std::future_status::ready) << log_a.str();
  stop_b.request();
  if (rb.valid()) rb.get();
  EXPECT_EQ(ra.get(), perception::kRunCompleted) << log_a.str();
  EXPECT_EQ(a.counters().cycles, 3u);
  EXPECT_GE(a.counters().foreign_states, 1u);
  EXPECT_GE(states.status().foreign, 1) << "the planner's reader took b's states";
  EXPECT_THAT(log_a.str(), HasSubstr("a second source publishes world states on this domain"));
}

TEST_F(ServicesBadInput,
       ARecordIsReplayedInOrderWithFreshStampsAndACutFileEndsTheReplayWithItsOffset) {
  const std::string path = ::testing::TempDir() + "/replay.gpgrec";
  std::vector<messages::WorldState> written;
  {
    records::RecordWriter out(path, {.scenario = scene.name, .writer = "test"});
    for (std::uint64_t c = 0; c < 5; ++c) {
      messages::WorldState w = world(c);
      w.stamp_ns = 1'000'000'000 + static_cast<std::int64_t>(c) * 200'000'000;  // a past run
      for (auto& v : w.vehicles) v.px += 0.9 * static_cast<double>(c);
      out.write({w.stamp_ns, "gpgstack/world_state", w});
      written.push_back(w);
    }
  }
  const auto replay = [&](const std::string& file, int expected_code) {
    CapturedLog log;
    perception::PerceptionConfig config;
    config.source = perception::Source::Record;
    config.record_in = file;
    config.rate = 10.0;  // 0.2 s steps in 20 ms
    perception::PerceptionNode node(config, scene, *node_dds, clock, *log.logger, "", "");
    auto states = test_dds->create_subscriber<messages::WorldState>(
        transport::MessageTraits<messages::WorldState>::default_topic,
        transport::qos_profile("state"), {.on_event = {}, .on_message = {}, .queue_depth = 16});
    EXPECT_TRUE(states.wait_for_matched(1, 10s));
    std::this_thread::sleep_for(200ms);  // the writer's side of the match, too
    const std::int64_t start = clock.stamp_now_ns();
    service::StopFlag stop;
    EXPECT_EQ(node.run(stop), expected_code) << log.str();
    std::vector<messages::WorldState> got;
    while (auto w = states.take(500ms)) got.push_back(*w);
    for (const messages::WorldState& w : got) EXPECT_GE(w.stamp_ns, start);  // stamped anew
    return std::pair{got, log.str()};
  };
  const auto [got, log] = replay(path, perception::kRunCompleted);
  ASSERT_EQ(got.size(), written.size()) << log;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].cycle, written[i].cycle);
    EXPECT_EQ(got[i].vehicles, written[i].vehicles);
  }
  // Cut in the middle of the fourth record: three are replayed, then a clear error.
  const std::string cut = ::testing::TempDir() + "/replay-cut.gpgrec";
  std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(cut, size - (size / 5) - 10);
  const auto [partial, cut_log] = replay(cut, 1);
  EXPECT_GE(partial.size(), 3u);
  EXPECT_LT(partial.size(), written.size());
  EXPECT_THAT(cut_log, HasSubstr("replay-cut.gpgrec: byte "));
  EXPECT_THAT(cut_log, HasSubstr("records before it are intact"));
}

}  // namespace
}  // namespace gpgstack
