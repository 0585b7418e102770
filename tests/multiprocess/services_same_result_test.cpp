// The merging scenario run as separate processes (deploy/launch.sh: perception
// replay, planner, learner, each its own DDS participant) in lockstep, in the
// deterministic limit mode, gives the in-process tool's closed-loop trajectory,
// potential and violation, for all eight runs, on Fast DDS, on Cyclone DDS and
// with vendors mixed; and so does the merging scene with the exact collision
// model, whose planner gates its plans as the closed loop does.
#include "gpgstack/config/node.hpp"
#include "gpgstack/records/record_file.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

namespace gpgstack {
namespace {

constexpr double kTolerance = 1e-9;

using Key = std::tuple<std::string, std::string, bool>;

// An in-process run and its cars' progress (what the result file must report).
struct Reference {
  simulation::RunResult run;
  std::vector<simulation::CarProgress> progress;
};

// The in-process runs of a scenario: all eight, or the stubborn human with a
// courteous belief only (fixed and learning).
std::map<Key, Reference> in_process(const std::string& path, bool all_eight) {
  const scenario::Scenario s =
      simulation::with_limit_mode(scenario::load_scenario(path), solver::LimitMode::Deterministic);
  simulation::ClosedLoopOptions options;
  options.planner.solver = s.solver;
  std::map<Key, Reference> out;
  for (const bool learning : {false, true})
    for (const char* human : {"courteous", "stubborn"})
      for (const char* belief : {"courteous", "stubborn"}) {
        if (!all_eight && !(std::string(human) == "stubborn" && std::string(belief) == "courteous"))
          continue;
        simulation::OnlineBeliefLearner learner(s);
        Reference& r = out[{human, belief, learning}];
        r.run = simulation::run_closed_loop(s, {human, belief, learning}, options, {&learner});
        r.progress = simulation::measure_progress(s, r.run);
      }
  return out;
}

const std::map<Key, Reference>& references() {
  static const std::map<Key, Reference> runs = in_process(scenario::testing::merging_path(), true);
  return runs;
}

/// `alongside`: a command run in the background while the launch runs (its
/// output in OUT-alongside.log), waited for after it.
void expect_same_as_in_process(const std::string& dds,
                               const std::map<Key, Reference>& runs = references(),
                               const std::string& launch_args = "", const std::string& name = "",
                               const std::string& alongside = "") {
  const std::string out = std::string(GPGSTACK_TEST_OUTPUT) + "/same-result-" + dds + name;
  std::filesystem::remove_all(out);
  std::string command = std::string(GPGSTACK_SOURCE_DIR) + "/deploy/launch.sh --build-dir " +
                        GPGSTACK_BUILD_DIR + " --dds " + dds + " --out " + out + " " + launch_args +
                        " > " + out + ".log 2>&1";
  if (!alongside.empty())
    command = "(" + alongside + ") > " + out + "-alongside.log 2>&1 & " + command +
              "; status=$?; wait; exit $status";
  std::filesystem::create_directories(out);
  ASSERT_EQ(std::system(command.c_str()), 0) << "launch failed: see " << out << ".log";
  for (const auto& [key, expected] : runs) {
    const simulation::RunResult& reference = expected.run;
    const auto& [human, belief, learning] = key;
    const std::string dir = out + "/" + human + "-" + belief + (learning ? "-learning" : "-fixed");
    SCOPED_TRACE(dir);
    // The trajectory: every world state perception published, and the final one.
    records::RecordReader in(dir + "/world.gpgrec");
    std::size_t step = 0;
    double max_diff = 0.0;
    while (std::optional<records::RecordEntry> e = in.next()) {
      const auto& world = std::get<messages::WorldState>(e->message);
      if (e->topic == "final_state") continue;
      ASSERT_LT(step, reference.steps.size());
      ASSERT_EQ(world.cycle, step);
      for (const messages::VehicleState& v : world.vehicles) {
        const Eigen::Vector4d& x = reference.steps[step].states[static_cast<std::size_t>(v.id)];
        max_diff = std::max({max_diff, std::abs(v.px - x[0]), std::abs(v.py - x[1]),
                             std::abs(v.heading - x[2]), std::abs(v.speed - x[3])});
      }
      ++step;
    }
    EXPECT_FALSE(in.error().has_value());
    EXPECT_EQ(step, reference.steps.size());
    EXPECT_LE(max_diff, kTolerance);
    const config::Document result = config::Document::load(dir + "/result.yaml");
    config::Map m = result.root().map();
    EXPECT_NEAR(m.required("potential_shared_per_player").number(),
                reference.potential_shared_per_player, kTolerance);
    EXPECT_NEAR(m.required("potential_shared_once").number(), reference.potential_shared_once,
                kTolerance);
    EXPECT_NEAR(m.required("max_violation").number(), reference.max_violation, kTolerance);
    EXPECT_EQ(m.required("applied_from_plan").int_in(0, 1000), 55);
    EXPECT_EQ(m.required("lockstep_timeouts").int_in(0, 1000), 0);
    // The cars' progress: whether and when each met its goal, as in one process.
    const std::vector<config::Node> progress = m.required("progress").items();
    ASSERT_EQ(progress.size(), expected.progress.size());
    for (std::size_t i = 0; i < progress.size(); ++i) {
      config::Map p = progress[i].map();
      const simulation::CarProgress& want = expected.progress[i];
      EXPECT_EQ(p.required("goal").boolean(), want.has_goal);
      EXPECT_EQ(p.required("completed").boolean(), want.completed);
      EXPECT_EQ(p.required("completed_step").int_in(-1, 1000), want.completed_step);
      EXPECT_NEAR(p.required("distance").number(), want.distance, kTolerance);
    }
  }
}

TEST(ServicesSameResult, AllEightRunsOnCycloneDds) { expect_same_as_in_process("cyclonedds"); }
TEST(ServicesSameResult, AllEightRunsOnFastDds) { expect_same_as_in_process("fastdds"); }
TEST(ServicesSameResult, AllEightRunsWithVendorsMixed) { expect_same_as_in_process("mixed"); }
TEST(ServicesSameResult, ExactCollisionModelOnCycloneDds) {
  const std::string path =
      std::string(GPGSTACK_SOURCE_DIR) + "/config/scenarios/merging.exact.yaml";
  expect_same_as_in_process("cyclonedds", in_process(path, false),
                            "--scenario " + path + " --human stubborn --belief courteous",
                            "-exact");
}

// Trust per sender, measured by the result: while the stack runs, a peer of no
// service (tests/faults/hostile_peer.cpp, `forged,ahead`) answers real messages
// with well-formed forged ones: right after each of red's plans one for the same
// cycle and one for the next with other in-bounds inputs, one with cycle 10^12 and
// one with a = 1e300; right after each world state a copy with another vehicle
// moved 3 m, and one of the next cycle, stamped a step later. In lockstep with
// deterministic limits the result must still be the one-process run's, to 1e-9:
// trajectory, potential, violation, and so the smallest distance and the
// progress. With every reader accepting any writer the next-cycle forgeries are
// acted on (the car applies the forged plan, the planner answers the forged state
// first) and this test fails: measured by making transport::default_trust accept
// any writer. (The same-cycle forgeries alone come too late to change a lockstep
// run.) On each vendor and with vendors mixed. Under DDS Security the same holds
// for a compromised car's identity (tests/multiprocess/two-cars-sharing.sh).
// `dds`: the stack's vendors (fastdds, cyclonedds or mixed); the peer writes with
// `peer_vendor`.
void expect_forgeries_change_nothing(const std::string& dds, const std::string& peer_vendor) {
  const std::string path =
      std::string(GPGSTACK_SOURCE_DIR) + "/config/scenarios/merging.exact.yaml";
  std::map<Key, Reference> fixed = in_process(path, false);
  fixed.erase({"stubborn", "courteous", true});
  const std::string peer =
      std::string(GPGSTACK_BUILD_DIR) + "/tests/faults/gpgstack-hostile-peer --scenario " + path +
      " --car red --cases forged,ahead --repeat 10 --gap-ms 1 --dds " + peer_vendor;
  expect_same_as_in_process(
      dds, fixed, "--scenario " + path + " --human stubborn --belief courteous --learning fixed",
      "-forged", peer);
  // The peer did send, each case right after a real message (else this test
  // could not fail).
  const std::string log =
      std::string(GPGSTACK_TEST_OUTPUT) + "/same-result-" + dds + "-forged-alongside.log";
  std::ifstream in(log);
  std::map<std::string, int> sent;
  for (std::string word, name, topic; in >> word;)
    if (word == "sent" && in >> name >> topic) in >> sent[name];
  for (const char* c : {"plan_forged_in_bounds", "plan_cycle_1e12", "plan_input_1e300",
                        "world_modified_copy", "plan_next_cycle", "world_next_cycle"})
    EXPECT_GE(sent[c], 5) << c << " (" << log << ")";
}

TEST(ServicesSameResult, ForgedPlansAndWorldStatesFromAnotherWriterChangeNothing) {
  expect_forgeries_change_nothing("mixed", "fastdds");
}
TEST(ServicesSameResult, ForgedPlansAndWorldStatesChangeNothingOnFastDds) {
  expect_forgeries_change_nothing("fastdds", "fastdds");
}
TEST(ServicesSameResult, ForgedPlansAndWorldStatesChangeNothingOnCycloneDds) {
  expect_forgeries_change_nothing("cyclonedds", "cyclonedds");
}

}  // namespace
}  // namespace gpgstack
