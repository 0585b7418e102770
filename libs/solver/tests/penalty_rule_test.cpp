#include "gpgstack/solver/alm_solver.hpp"

#include <gtest/gtest.h>

namespace gpgstack::solver {
namespace {

TEST(PenaltyRule, WorstComponentGrowsByTheFactorOthersInProportion) {
  const PenaltyRule rule{
      .initial_penalty = 1, .update_factor = 10, .increase_threshold = 0.1, .max_penalty = 1e9};
  Vec penalty = Vec::Ones(3);
  rule.update(Eigen::Vector3d(2.0, -0.5, 0.0), Vec::Zero(3), /*first=*/true, penalty);
  EXPECT_DOUBLE_EQ(penalty[0], 10.0);  // 10·2/2
  EXPECT_DOUBLE_EQ(penalty[1], 2.5);   // 10·0.5/2
  EXPECT_DOUBLE_EQ(penalty[2], 1.0);   // max(1, 0) keeps it
}

TEST(PenaltyRule, ComponentThatShrankEnoughKeepsItsPenalty) {
  const PenaltyRule rule{
      .initial_penalty = 1, .update_factor = 5, .increase_threshold = 0.1, .max_penalty = 30};
  Vec penalty = Eigen::Vector2d(4.0, 20.0);
  // Component 0 went from 1 to 0.05 (< 0.1·1): kept. Component 1 from 1 to 0.5: grows,
  // by 5·0.5/0.5 = 5, capped at 30.
  rule.update(Eigen::Vector2d(0.05, 0.5), Eigen::Vector2d(1.0, 1.0), false, penalty);
  EXPECT_DOUBLE_EQ(penalty[0], 4.0);
  EXPECT_DOUBLE_EQ(penalty[1], 30.0);
}

TEST(PenaltyRule, PlainRuleMultipliesEveryViolatedComponentByTheFactor) {
  const PenaltyRule rule{.initial_penalty = 0.1,
                         .update_factor = 5,
                         .increase_threshold = 0.1,
                         .max_penalty = 1e12,
                         .proportional = false};
  Vec penalty = Vec::Constant(3, 0.1);
  rule.update(Eigen::Vector3d(2.0, -0.5, 0.0), Vec::Zero(3), /*first=*/true, penalty);
  EXPECT_DOUBLE_EQ(penalty[0], 0.5);
  EXPECT_DOUBLE_EQ(penalty[1], 0.5);
  EXPECT_DOUBLE_EQ(penalty[2], 0.1);  // satisfied: unchanged
}

TEST(PenaltyRule, CheckRejectsOutOfRangeValues) {
  EXPECT_EQ(PenaltyRule{}.check("p"), "");
  EXPECT_NE(PenaltyRule{.initial_penalty = 0}.check("p").find("p.initial_penalty = 0"),
            std::string::npos);
  EXPECT_NE(PenaltyRule{.update_factor = 0.5}.check("p").find("p.update_factor"),
            std::string::npos);
  const PenaltyRule inverted{.initial_penalty = 10, .max_penalty = 1};
  EXPECT_NE(inverted.check("p").find("max_penalty"), std::string::npos);
}

}  // namespace
}  // namespace gpgstack::solver
