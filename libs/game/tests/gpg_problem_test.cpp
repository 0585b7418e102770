#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/scenario/merging_fixture.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/solver/gradient_check.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gpgstack::game {
namespace {

using scenario::load_scenario;
using scenario::parse_scenario;
using scenario::Scenario;
namespace testing = scenario::testing;

using solver::Index;

// Inputs inside their box; the exact model's free separators: φ ∈ [−π, π],
// s ∈ [−3, 3] m.
Vec random_inputs(const GpgProblem& problem, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const solver::Box& box = problem.variable_bounds();
  const game::GameLayout& layout = problem.layout();
  Vec u(box.size());
  for (Index i = 0; i < u.size(); ++i) {
    if (i < layout.separator_offset) {
      u[i] = box.lower[i] + (box.upper[i] - box.lower[i]) * unit(rng);
    } else if (std::isfinite(box.lower[i])) {
      u[i] = box.lower[i] + unit(rng);  // OBCA's duals, ≥ 0
    } else {
      const bool angle = (i - layout.separator_offset) % 2 == 0;
      u[i] = (angle ? M_PI : 3.0) * (2 * unit(rng) - 1);
    }
  }
  return u;
}

// At random inputs: more than `active` collision constraints nonzero, and the
// adjoint gradients equal to central differences.
void expect_exact_gradients(GpgProblem& problem, std::uint64_t seed, int active) {
  const Vec u = random_inputs(problem, seed);
  Vec h(problem.dimensions().p), g(problem.dimensions().m);
  problem.eval_f_g_h(u, g, h);
  if (active > 0) {
    EXPECT_GT((h.array() != 0).count(), active) << "collision constraints should be active";
  }
  const solver::GradientCheckResult r =
      solver::check_gradients(problem, u, {.step = 1e-6, .seed = seed});
  EXPECT_LT(r.grad_f, 1e-6);
  EXPECT_LT(r.grad_g_prod, 1e-6);
  EXPECT_LT(r.grad_h_prod, 1e-6);
  EXPECT_LT(r.fused, 1e-12);
}

// The merging scene with the exact collision model and a 0.3 m margin.
std::string exact_merging() {
  return testing::merging_with(
      "  epsilon: 1.0e-4      # rectangle enlargement in the product constraints\n"
      "  nose_scale: 10       # weight of the nose constraints\n",
      "  model: separating_hyperplane\n  margin: 0.3\n");
}

TEST(GpgProblem, MergingGameHasThePapersSize) {
  const Scenario s = load_scenario(testing::merging_path());
  GpgProblem problem(s.game);
  const solver::ProblemDimensions d = problem.dimensions();
  EXPECT_EQ(d.n, 45);   // red 2 × 15, yellow 1 × 15
  EXPECT_EQ(d.m, 120);  // red's 8 road constraints × 15
  EXPECT_EQ(d.p, 750);  // 5 pairs × 10 × 15
  EXPECT_EQ(problem.input_offset(1), 30);
  EXPECT_EQ(problem.variable_bounds().upper[1], 0.5);    // red's δ₀
  EXPECT_EQ(problem.variable_bounds().lower[30], -2.0);  // yellow's a₀
}

// One stage from the initial scene with u = 0 (horizon 1): red moves to (4, 3),
// yellow to (1, 0), blue to (8, 0). P = 0.05·3² + 4e^{−4} (red–blue) + 4e^{−3.125}
// (red–yellow, once) + 0 (yellow's headway is exactly 3) = 0.69901.
TEST(GpgProblem, OneStagePotentialMatchesTheHandComputedValue) {
  const Scenario s = parse_scenario(testing::merging_with("horizon: 15", "horizon: 1"), "h1");
  GpgProblem problem(s.game);
  problem.set_initial_states(s.initial_states);
  const Vec u = Vec::Zero(3);
  EXPECT_NEAR(problem.eval_f(u), 0.45 + 4 * std::exp(-4.0) + 4 * std::exp(-3.125), 1e-12);
  EXPECT_NEAR(problem.eval_f(u), 0.69901, 1e-5);
  const auto& red = problem.trajectory(u, 0);
  EXPECT_EQ(red[1], Eigen::Vector4d(4, 3, 0, 5));
}

// Gradients of f, J_gᵀy and J_hᵀv by the adjoint sweep against central differences,
// in a scene where collision and road constraints are active.
TEST(GpgProblem, AdjointGradientsMatchFiniteDifferences) {
  const Scenario s = load_scenario(testing::merging_path());
  GpgProblem problem(s.game);
  std::vector<Eigen::Vector4d> overlapping = s.initial_states;
  overlapping[0] = Eigen::Vector4d(0.5, 0.8, -0.1, 5.0);  // red on top of yellow
  overlapping[2] = Eigen::Vector4d(3.5, 0.4, 0.0, 4.0);   // blue close ahead
  for (const bool overlap : {false, true}) {
    problem.set_initial_states(overlap ? overlapping : s.initial_states);
    for (std::uint64_t seed : {1u, 2u}) {
      expect_exact_gradients(problem, seed, overlap ? 5 : 0);
    }
  }
}

// Curvature products ∇²P·v + J_gᵀ(w_g∘J_g·v) + J_hᵀ(w_h∘J_h·v) against central
// differences of the adjoint gradient and of the constraints, with constraints
// active (red on top of yellow) and random positive weights.
TEST(GpgProblem, CurvatureProductsMatchFiniteDifferences) {
  const Scenario s = load_scenario(testing::merging_path());
  GpgProblem problem(s.game);
  std::vector<Eigen::Vector4d> overlapping = s.initial_states;
  overlapping[0] = Eigen::Vector4d(0.5, 0.8, -0.1, 5.0);
  overlapping[2] = Eigen::Vector4d(3.5, 0.4, 0.0, 4.0);
  problem.set_initial_states(overlapping);
  const solver::ProblemDimensions d = problem.dimensions();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::uint64_t seed : {3u, 4u}) {
    const Vec u = random_inputs(problem, seed);
    Vec v(d.n), w_g(d.m), w_h(d.p);
    for (Index i = 0; i < d.n; ++i) v[i] = 2 * unit(rng) - 1;
    for (Index j = 0; j < d.m; ++j) w_g[j] = unit(rng);
    for (Index j = 0; j < d.p; ++j) w_h[j] = unit(rng);
    Vec product(d.n);
    problem.eval_gauss_newton_prod(u, v, w_g, w_h, product);

    constexpr double step = 1e-6;
    const Vec up = u + step * v, um = u - step * v;
    Vec grad_p(d.n), grad_m(d.n), g_p(d.m), g_m(d.m), h_p(d.p), h_m(d.p);
    problem.eval_grad_f(up, grad_p);
    problem.eval_grad_f(um, grad_m);
    problem.eval_f_g_h(up, g_p, h_p);
    problem.eval_f_g_h(um, g_m, h_m);
    const Vec hessian_v = (grad_p - grad_m) / (2 * step);
    const Vec jg_v = (g_p - g_m) / (2 * step), jh_v = (h_p - h_m) / (2 * step);
    EXPECT_GT((jh_v.array().abs() > 1e-3).count(), 5) << "collision constraints should move";
    Vec jg_t(d.n), jh_t(d.n);
    problem.eval_grad_g_prod(u, w_g.cwiseProduct(jg_v), jg_t);
    problem.eval_grad_h_prod(u, w_h.cwiseProduct(jh_v), jh_t);
    const Vec expected = hessian_v + jg_t + jh_t;
    EXPECT_LT((product - expected).lpNorm<Eigen::Infinity>(),
              1e-5 * std::max(1.0, expected.lpNorm<Eigen::Infinity>()))
        << "seed " << seed;
  }
}

TEST(GpgProblem, ExactModelAddsOneSeparatorPerPairAndStep) {
  const Scenario s = parse_scenario(exact_merging(), "exact");
  GpgProblem problem(s.game);
  const solver::ProblemDimensions d = problem.dimensions();
  EXPECT_EQ(d.n, 45 + 5 * 2 * 15);  // + (φ, s) per pair and step
  EXPECT_EQ(d.p, 5 * 16 * 15);      // 8 at each end of every step
  EXPECT_EQ(problem.layout().separator_offset, 45);
  EXPECT_TRUE(std::isinf(problem.variable_bounds().upper[45]));
  problem.set_initial_states(s.initial_states);
  // Half of the 0.3 m margin and of the 2δ allowance, plus each car's swing.
  const auto& m = problem.evaluator().separator_margins(0);  // red–yellow
  EXPECT_GT(m[0], 0.16);
  EXPECT_GT(m[0], m[1]);  // the bicycle swings more than the double integrator
  EXPECT_LT(m[0], 0.16 + 0.2);
}

// The side guide holds each separator's angle near the axis it was given, so a
// solve keeps the pair's side; released, the angles are free again.
TEST(GpgProblem, SeparatorSidesAreHeldAndReleased) {
  const Scenario s = parse_scenario(exact_merging(), "exact");
  GpgProblem problem(s.game);
  problem.set_initial_states(s.initial_states);
  Vec u = Vec::Zero(problem.dimensions().n);
  problem.initialize_separators(u);
  const solver::Index phi = problem.layout().separator_index(3, 0);  // red–yellow, stage 3
  problem.hold_separator_sides(u, 0.5);
  EXPECT_DOUBLE_EQ(problem.variable_bounds().lower[phi], u[phi] - 0.5);
  EXPECT_DOUBLE_EQ(problem.variable_bounds().upper[phi], u[phi] + 0.5);
  EXPECT_TRUE(std::isinf(problem.variable_bounds().upper[phi + 1]));  // the offset stays free
  EXPECT_EQ(problem.variable_bounds().upper[1], 0.5);                 // red's δ₀ as before
  EXPECT_THROW(problem.hold_separator_sides(u, 0.0), std::invalid_argument);
  problem.release_separator_sides();
  EXPECT_TRUE(std::isinf(problem.variable_bounds().lower[phi]));
  EXPECT_TRUE(std::isinf(problem.variable_bounds().upper[phi]));
}

// The same adjoint check with the exact model, its separators among the variables.
TEST(GpgProblem, ExactModelAdjointGradientsMatchFiniteDifferences) {
  const Scenario s = parse_scenario(exact_merging(), "exact");
  GpgProblem problem(s.game);
  std::vector<Eigen::Vector4d> close = s.initial_states;
  close[0] = Eigen::Vector4d(0.5, 2.2, -0.1, 5.0);  // red just above yellow
  close[2] = Eigen::Vector4d(4.5, 0.4, 0.0, 4.0);   // blue close ahead
  problem.set_initial_states(close);
  for (std::uint64_t seed : {1u, 2u, 3u}) expect_exact_gradients(problem, seed, 50);
}

// The same check with the dual (OBCA) model, its nonnegative duals among the
// variables.
TEST(GpgProblem, ObcaModelAdjointGradientsMatchFiniteDifferences) {
  const Scenario s = parse_scenario(
      testing::merging_with(
          "  epsilon: 1.0e-4      # rectangle enlargement in the product constraints\n"
          "  nose_scale: 10       # weight of the nose constraints\n",
          "  model: dual_obca\n  margin: 0.3\n"),
      "obca");
  GpgProblem problem(s.game);
  EXPECT_EQ(problem.dimensions().n, 45 + 5 * 8 * 15);
  EXPECT_EQ(problem.variable_bounds().lower[45], 0.0);
  std::vector<Eigen::Vector4d> close = s.initial_states;
  close[0] = Eigen::Vector4d(0.5, 2.2, -0.1, 5.0);
  close[2] = Eigen::Vector4d(4.5, 0.4, 0.0, 4.0);
  problem.set_initial_states(close);
  for (std::uint64_t seed : {1u, 2u}) expect_exact_gradients(problem, seed, 50);
}

// The GPG condition (Definition 1): P's gradient with respect to a player's own
// inputs equals that of the player's own cost J^ν = private + shared terms.
TEST(GpgProblem, PotentialGradientEqualsEachPlayersOwnCostGradient) {
  const Scenario s = load_scenario(testing::merging_path());
  GpgProblem problem(s.game);
  problem.set_initial_states(s.initial_states);
  const Vec u = random_inputs(problem, 5);
  Vec grad(u.size());
  problem.eval_grad_f(u, grad);
  for (int p = 0; p < 2; ++p) {
    Vec up = u;
    for (int j = 0; j < problem.input_count(p) * s.game.horizon; ++j) {
      const Index i = problem.input_offset(p) + j;
      const double h = 1e-6;
      up[i] = u[i] + h;
      const double plus = problem.player_cost(up, p);
      up[i] = u[i] - h;
      const double minus = problem.player_cost(up, p);
      up[i] = u[i];
      EXPECT_NEAR(grad[i], (plus - minus) / (2 * h), 1e-6) << "player " << p << " input " << j;
    }
  }
  // And the potential is not simply the sum of the players' costs: that would
  // count the shared Gaussian twice.
  const double shared_twice = problem.player_cost(u, 0) + problem.player_cost(u, 1);
  EXPECT_GT(shared_twice - problem.eval_f(u), 1e-3);
}

TEST(GpgProblem, BadStatesAndParametersAreRejected) {
  const Scenario s = load_scenario(testing::merging_path());
  GpgProblem problem(s.game);
  std::vector<Eigen::Vector4d> states = s.initial_states;
  states[1][3] = std::nan("");
  try {
    problem.set_initial_states(states);
    FAIL() << "NaN state accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'yellow' is not finite"), std::string::npos);
  }
  states.pop_back();
  EXPECT_THROW(problem.set_initial_states(states), std::invalid_argument);
  EXPECT_THROW(problem.set_parameters({1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::game
