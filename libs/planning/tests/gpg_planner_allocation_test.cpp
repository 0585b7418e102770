// DEVELOPERS.md: no heap allocation in the planner's solve loop after warm-up. A
// whole planning cycle (states in, warm start shifted, GPG solved) is counted.
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "malloc_counter.hpp"

#include <gtest/gtest.h>

namespace gpgstack::planning {
namespace {

TEST(GpgPlannerAllocation, PlanningCycleAllocatesNothingAfterTheFirst) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
  GpgPlanner planner(s.game, s.game.parameter_values(), {.solver = s.solver});
  std::vector<Eigen::Vector4d> states = s.initial_states;
  planner.plan(states);  // warm-up
  for (int step = 0; step < 3; ++step) {
    for (auto& x : states) x[0] += 1.0;  // the scene moves on
    const long before = gpgstack_allocation_count();
    const solver::AlmStats& stats = planner.plan(states);
    EXPECT_EQ(gpgstack_allocation_count() - before, 0) << "step " << step;
    EXPECT_GT(stats.inner.iterations, 0);
  }
}

// The exact model's cycle: the side guide's solve, the guided solve with the
// separators' sides held and, where it misses the tolerance, the solve from the
// shifted plan.
TEST(GpgPlannerAllocation, ExactModelCycleWithItsSideGuideAllocatesNothingAfterTheFirst) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  ASSERT_TRUE(s.game.collision.guide.enabled);
  GpgPlanner planner(s.game, s.game.parameter_values(), {.solver = s.solver});
  std::vector<Eigen::Vector4d> states = s.initial_states;
  planner.plan(states);  // warm-up
  for (int step = 0; step < 3; ++step) {
    for (auto& x : states) x[0] += 1.0;
    const long before = gpgstack_allocation_count();
    planner.plan(states);
    EXPECT_EQ(gpgstack_allocation_count() - before, 0) << "step " << step;
    EXPECT_TRUE(planner.plan_source().guide_tried);
    EXPECT_GT(planner.plan_source().guide.inner.iterations, 0);
  }
}

}  // namespace
}  // namespace gpgstack::planning
