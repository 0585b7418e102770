#include "gpgstack/planning/plan_shifter.hpp"

#include <gtest/gtest.h>

namespace gpgstack::planning {
namespace {

TEST(PlanShifter, ShiftsStageBlocksAndFillsTheLastStage) {
  // Two players: the first with 2 inputs × 3 stages at offset 0, the second with
  // 1 input × 3 stages at offset 6.
  solver::Vec u(9);
  u << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  shift_stages(u, 0, 2, 3, 0.0);
  shift_stages(u, 6, 1, 3, -1.0);
  solver::Vec expected(9);
  expected << 3, 4, 5, 6, 0, 0, 8, 9, -1;
  EXPECT_EQ(u, expected);
}

TEST(PlanShifter, EmptyBlocksAreANoOp) {
  solver::Vec u = solver::Vec::LinSpaced(4, 1, 4);
  shift_stages(u, 0, 0, 4, 0.0);
  EXPECT_EQ(u, solver::Vec::LinSpaced(4, 1, 4));
}

}  // namespace
}  // namespace gpgstack::planning
