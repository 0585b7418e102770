// scenario::exact_variant: the paper's merging scene with the exact model's
// settings (merging.exact.yaml's) and every pair with a player in it, or the
// file's own pairs; the obstacles' pair (blue, white) is never listed.
#include "gpgstack/scenario/exact_variant.hpp"

#include "gpgstack/scenario/merging_fixture.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace gpgstack::scenario {
namespace {

TEST(ExactVariant, MergingWithEveryPairThatHasAPlayer) {
  const Scenario paper = load_scenario(testing::merging_path());
  const Scenario exact = exact_variant(paper);
  EXPECT_EQ(exact.game.collision.model, game::CollisionModel::SeparatingHyperplane);
  EXPECT_DOUBLE_EQ(exact.game.collision.margin, 0.3);
  EXPECT_DOUBLE_EQ(exact.game.collision.tolerance_allowance,
                   2.0 * paper.solver.constraint_tolerance);
  EXPECT_TRUE(exact.game.collision.guide.enabled);
  EXPECT_DOUBLE_EQ(exact.solver.quadratic_penalty.initial_penalty, 10.0);
  // red 0, yellow 1 (players); blue 2, white 3 (obstacles).
  const std::vector<std::array<int, 2>> every{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}};
  EXPECT_EQ(exact.game.collision_pairs, every);
  // The same settings as the shipped exact scene.
  const Scenario shipped =
      load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.exact.yaml");
  EXPECT_DOUBLE_EQ(exact.game.collision.margin, shipped.game.collision.margin);
  EXPECT_DOUBLE_EQ(exact.game.collision.tolerance_allowance,
                   shipped.game.collision.tolerance_allowance);
  EXPECT_DOUBLE_EQ(exact.solver.quadratic_penalty.initial_penalty,
                   shipped.solver.quadratic_penalty.initial_penalty);
  EXPECT_DOUBLE_EQ(exact.solver.max_time.count(), shipped.solver.max_time.count());
  EXPECT_DOUBLE_EQ(exact.solver.inner.max_time.count(), shipped.solver.inner.max_time.count());
}

TEST(ExactVariant, KeepsTheFilesPairsWhenAsked) {
  const Scenario paper = load_scenario(testing::merging_path());
  const Scenario exact = exact_variant(paper, {.every_pair = false});
  EXPECT_EQ(exact.game.collision_pairs, paper.game.collision_pairs);
  EXPECT_EQ(exact.game.collision.model, game::CollisionModel::SeparatingHyperplane);
}

}  // namespace
}  // namespace gpgstack::scenario
