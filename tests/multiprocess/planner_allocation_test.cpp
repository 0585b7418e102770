// The planner's cycle (take, convert, solve, convert, write) allocates nothing of
// its own after warm-up, measured per thread inside a running PlannerNode on each
// DDS vendor: its solve thread allocates nothing; its cycle thread allocates only
// what the vendor's write of the plan allocates inside the DDS library, which is
// measured alone, with the same vendor, on the test's thread. The DDS library's
// own threads (receive, events) allocate as they please and are not counted.
#include "planner_node.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/service/clock.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/qos.hpp"
#include "malloc_counter.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

namespace gpgstack {
namespace {

using namespace std::chrono_literals;

int this_tid() { return static_cast<int>(syscall(SYS_gettid)); }

/// The kernel id of this process's thread named `name`, or −1.
int thread_named(const std::string& name) {
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string n;
    std::getline(comm, n);
    if (n == name) return std::stoi(task.path().filename().string());
  }
  return -1;
}

class PlannerAllocation : public ::testing::TestWithParam<transport::Vendor> {};

TEST_P(PlannerAllocation, TheCycleAllocatesOnlyInsideTheVendorsWrite) {
  // The cycle thread's events (service::Notifier: "plan N STATUS WHY" every cycle)
  // are part of the cycle: they go to /dev/null here, as a launcher's file takes
  // them, before the process's notifier is first asked for.
  static const int notify_fd = ::open("/dev/null", O_WRONLY);
  ASSERT_GE(notify_fd, 0);
  ::setenv("GPGSTACK_NOTIFY_FD", std::to_string(notify_fd).c_str(), 1);
  const scenario::Scenario scene = scenario::load_scenario(scenario::testing::merging_path());
  transport::ParticipantConfig pc;
  pc.vendor = GetParam();
  pc.name = "planner";
  auto node_dds = transport::Participant::create(pc);
  pc.name = "test";
  auto test_dds = transport::Participant::create(pc);
  const service::Clock& clock = service::SystemClock::instance();
  auto log =
      std::make_shared<spdlog::logger>("planner", std::make_shared<spdlog::sinks::null_sink_mt>());
  planner::PlannerConfig config;
  config.telemetry_every = 10000;  // figures to telemetry are not part of the cycle
  planner::PlannerNode node(config, scene, *node_dds, clock, *log);
  auto states = test_dds->create_publisher<messages::WorldState>(
      transport::MessageTraits<messages::WorldState>::default_topic,
      transport::qos_profile("state"));
  auto plans = test_dds->create_subscriber<messages::Plan>(
      transport::car_topic<messages::Plan>("red"), transport::qos_profile("plan"));
  ASSERT_TRUE(states.wait_for_matched(1, 10s));
  ASSERT_TRUE(plans.wait_for_matched(1, 10s));

  service::StopFlag stop;
  std::atomic<int> cycle_tid{-1};
  std::thread runner([&] {
    cycle_tid = this_tid();
    node.run(stop);
  });
  // The scene moves on as in a closed loop: each state is the last plan's
  // prediction one step ahead, so the warm start is the one a run would have.
  std::vector<Eigen::Vector4d> x = scene.initial_states;
  const std::vector<Eigen::Vector2d> u(x.size(), Eigen::Vector2d::Zero());
  const auto cycle = [&](std::uint64_t c) {
    for (int attempt = 0; attempt < 40; ++attempt) {
      ASSERT_TRUE(
          states.write(conversions::to_world_state(scene.game, {x, u}, c, clock.stamp_now_ns())));
      const auto until = std::chrono::steady_clock::now() + 250ms;
      while (std::chrono::steady_clock::now() < until)
        if (auto p = plans.take(20ms); p && p->cycle == c) {
          for (const messages::PredictedTrajectory& t : p->predictions)
            for (int k = 0; k < 4; ++k)
              x[static_cast<std::size_t>(t.vehicle_id)][k] = t.states[4 + k];
          return;
        }
    }
    FAIL() << "no plan for cycle " << c;
  };
  for (std::uint64_t c = 0; c < 10; ++c) cycle(c);  // warm-up
  const int solve_tid = thread_named("gpgstack-solve");
  ASSERT_GT(solve_tid, 0);
  const long cycle_before = gpgstack_thread_allocation_count(cycle_tid);
  const long solve_before = gpgstack_thread_allocation_count(solve_tid);
  constexpr int kCycles = 20;
  for (std::uint64_t c = 10; c < 10 + kCycles; ++c) cycle(c);
  const long cycle_allocs = gpgstack_thread_allocation_count(cycle_tid) - cycle_before;
  const long solve_allocs = gpgstack_thread_allocation_count(solve_tid) - solve_before;
  stop.request();
  runner.join();

  // The vendor's write alone: a plan like the planner's, written by this thread.
  auto probe = test_dds->create_publisher<messages::Plan>("gpgstack/allocation_probe",
                                                          transport::qos_profile("plan"));
  auto probe_reader = node_dds->create_subscriber<messages::Plan>("gpgstack/allocation_probe",
                                                                  transport::qos_profile("plan"));
  ASSERT_TRUE(probe.wait_for_matched(1, 10s));
  messages::Plan sample = *node.last_plan();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(probe.write(sample));  // warm-up
  const long write_before = gpgstack_thread_allocation_count(this_tid());
  for (int i = 0; i < kCycles; ++i) {
    sample.stamp_ns = clock.stamp_now_ns();
    ASSERT_TRUE(probe.write(sample));
  }
  const long write_allocs = gpgstack_thread_allocation_count(this_tid()) - write_before;

  std::printf(
      "%s: per cycle, solve thread %.2f allocations, cycle thread %.2f; the vendor's "
      "write of a plan alone %.2f\n",
      transport::to_string(GetParam()), static_cast<double>(solve_allocs) / kCycles,
      static_cast<double>(cycle_allocs) / kCycles, static_cast<double>(write_allocs) / kCycles);
  EXPECT_EQ(solve_allocs, 0) << "the solve thread allocated in " << kCycles << " cycles";
  // The vendor's own count per write varies a little between runs and under load
  // (Fast DDS: 29.1 to 29.6 per write seen), so a few allocations of slack over 20
  // cycles; anything gpgstack allocated per cycle would be 20 or more.
  EXPECT_LE(cycle_allocs, write_allocs + kCycles / 4)
      << "the cycle thread allocated more than the vendor's writes of its plans";
}

INSTANTIATE_TEST_SUITE_P(BothVendors, PlannerAllocation,
                         ::testing::Values(transport::Vendor::CycloneDds,
                                           transport::Vendor::FastDds),
                         [](const ::testing::TestParamInfo<transport::Vendor>& param_info) {
                           return std::string(param_info.param == transport::Vendor::CycloneDds
                                                  ? "CycloneDds"
                                                  : "FastDds");
                         });

}  // namespace
}  // namespace gpgstack
