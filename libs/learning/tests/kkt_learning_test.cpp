#include "gpgstack/learning/online_learner.hpp"
#include "gpgstack/planning/gpg_planner.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/solver/gradient_check.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gpgstack::learning {
namespace {

scenario::Scenario merging() {
  return scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) + "/scenarios/merging.yaml");
}

// An observation as the autonomous car makes it: it solves its GPG with its belief,
// the human applies the first input of the GPG solved with the true parameters.
Observation observe(const scenario::Scenario& s, const std::vector<Eigen::Vector4d>& states,
                    const std::vector<double>& belief, const std::vector<double>& truth,
                    const solver::AlmSolver::Options& options) {
  planning::GpgPlanner car(s.game, belief, {.solver = options});
  planning::GpgPlanner human(s.game, truth, {.solver = options});
  car.plan(states);
  human.plan(states);
  // Red applies its own plan's first input, yellow the one of the true game.
  std::vector<Eigen::Vector2d> applied(states.size(), Eigen::Vector2d::Zero());
  applied[0] = car.first_input(0);
  applied[1] = human.first_input(1);
  Observation o = make_observation(car.problem(), car.solution(), applied);
  return o;
}

// An observation at the scenario's start with red's corner moved into yellow, so
// that collision constraints are active, and moderate collision penalties.
Observation colliding_observation(const scenario::Scenario& s) {
  Observation o =
      observe(s, s.initial_states, s.game.parameter_values(), s.game.parameter_values(), s.solver);
  o.states[0] = Eigen::Vector4d(3.0, 2.1, -0.05, 5.0);
  o.collision_penalties.setConstant(0.5);
  return o;
}

// A random point near the warm start: completion inputs moved by up to ±5 % of
// their range, θ and the multipliers in [0, 0.2]. The objective stays O(100), so
// central differences are accurate to ~1e-8.
Vec random_point(KktLearningProblem& problem, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vec z = problem.warm_start(true);
  const solver::Box& box = problem.variable_bounds();
  for (Index i = 0; i < z.size(); ++i)
    z[i] = std::isfinite(box.upper[i])
               ? std::clamp(z[i] + 0.1 * (box.upper[i] - box.lower[i]) * (unit(rng) - 0.5),
                            box.lower[i], box.upper[i])
               : 0.2 * unit(rng);
  return z;
}

TEST(KktLearningProblem, GradientsIncludingHessianTermsMatchFiniteDifferences) {
  const scenario::Scenario s = merging();
  game::GpgProblem game_problem(s.game);
  const Observation o = colliding_observation(s);
  KktLearningProblem problem(game_problem.shared_definition(), game_problem.shared_layout(),
                             {.learned = s.learning->problem.learned,
                              .observations = 1,
                              .regularization = 0.5,
                              .constraint_scale = 10.0});
  problem.set_data(s.game.parameter_values(), {&o});
  EXPECT_EQ(problem.dimensions().n, 2 + 42 + 120 + 45);  // the reference's 209
  EXPECT_EQ(problem.dimensions().m, 120 + 45 + 120);
  std::mt19937_64 rng(3);
  const Vec z = random_point(problem, rng);
  const double value = problem.eval_f(z);
  EXPECT_LT(value, 1e4);
  const solver::GradientCheckResult r = solver::check_gradients(problem, z, {.step = 1e-5});
  EXPECT_LT(r.grad_f, 1e-6) << "objective " << value;
  EXPECT_LT(r.grad_g_prod, 1e-6);
  EXPECT_LT(r.fused, 1e-10);
  // The point must exercise the collision penalty: rebuild the game inputs (observed
  // first stage, then the completion) and count active collision constraints.
  Vec u(45);
  Index j = 2;
  for (Index i = 0; i < 45; ++i)
    u[i] = (i == 0 || i == 1 || i == 30) ? o.applied_first_inputs[i == 30 ? 2 : i] : z[j++];
  game_problem.set_initial_states(o.states);
  Vec g(120), h(750);
  game_problem.eval_f_g_h(u, g, h);
  EXPECT_GT((h.array() != 0).count(), 3);
}

TEST(KktLearningProblem, GaussNewtonProductsAreTheExactModel) {
  // H·v = 2J_rᵀJ_r·v + 2ξv_θ + J_gᵀ(w_g∘J_g·v): checked as a quadratic form against
  // central differences of r and g along v, and for symmetry.
  const scenario::Scenario s = merging();
  game::GpgProblem game_problem(s.game);
  const Observation o = colliding_observation(s);
  const double xi = 0.5;
  KktLearningProblem problem(game_problem.shared_definition(), game_problem.shared_layout(),
                             {.learned = s.learning->problem.learned,
                              .observations = 1,
                              .regularization = xi,
                              .constraint_scale = 10.0});
  problem.set_data(s.game.parameter_values(), {&o});
  const Index n = problem.dimensions().n, m = problem.dimensions().m;
  std::mt19937_64 rng(5);
  const Vec z = random_point(problem, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto random_vec = [&](Index size) {
    Vec v(size);
    for (Index i = 0; i < size; ++i) v[i] = unit(rng) - 0.5;
    return v;
  };
  Vec w_g = random_vec(m).cwiseAbs();
  const Vec none(0), zero_w = Vec::Zero(m);
  for (int trial = 0; trial < 3; ++trial) {
    const Vec a = random_vec(n), v = random_vec(n);
    Vec ha(n), hv(n), hv0(n);
    problem.eval_gauss_newton_prod(z, a, w_g, none, ha);
    problem.eval_gauss_newton_prod(z, v, w_g, none, hv);
    problem.eval_gauss_newton_prod(z, v, zero_w, none, hv0);
    EXPECT_NEAR(a.dot(hv), v.dot(ha), 1e-9 * (1 + std::abs(a.dot(hv))));  // symmetric

    const double step = 1e-6;
    const Vec zp = z + step * v, zm = z - step * v;
    const Vec r_plus = problem.stationarity_vector(zp, 0);  // a copy: the next call overwrites it
    const Vec jr_v = (r_plus - problem.stationarity_vector(zm, 0)) / (2 * step);
    Vec gp(m), gm(m);
    problem.eval_g(zp, gp);
    problem.eval_g(zm, gm);
    const Vec jg_v = (gp - gm) / (2 * step);
    const double objective_part = 2 * jr_v.squaredNorm() + 2 * xi * v.head(2).squaredNorm();
    EXPECT_NEAR(v.dot(hv0), objective_part, 1e-6 * objective_part);
    const double constraint_part = (w_g.array() * jg_v.array().square()).sum();
    EXPECT_NEAR(v.dot(hv) - v.dot(hv0), constraint_part, 1e-6 * (1 + constraint_part));
    EXPECT_GE(v.dot(hv), 0.0);
  }
}

// The merging scenario with another horizon.
scenario::Scenario merging_with_horizon(int horizon) {
  scenario::Scenario s = merging();
  s.game.horizon = horizon;
  return s;
}

// A recoverable case: yellow's acceleration weight is known and only its headway
// weight is learned, so the observed accelerations determine it (with both weights
// free and nothing else in yellow's cost, θ = 0 would explain anything). Yellow's
// headway to blue is off by a little, so the headway term shapes its plan while its
// first input stays inside its bounds (a saturated input says nothing: its bound
// multiplier absorbs any gradient); red drives far ahead. The learner starts from
// the courteous weight 0.02 and the car's own (courteous) plan; the truth is the
// stubborn 10. Over short horizons the estimate converges to it, with L = 1 and
// L = 2. (Over the full horizon of 15 the learning problem has spurious stationary
// points near θ = 0 that the local solver can end in: identifiability, not the
// derivatives, is the limit there; the paper reports the same.)
void expect_recovery(int horizon, const std::vector<double>& gap_errors) {
  const scenario::Scenario s = merging_with_horizon(horizon);
  const std::vector<double> truth =
      s.with_behaviour(s.game.parameter_values(), s.behaviour(1, "stubborn"));
  const std::vector<double> belief =
      s.with_behaviour(s.game.parameter_values(), s.behaviour(1, "courteous"));
  const int headway = s.game.parameter_index(1, "headway");
  solver::AlmSolver::Options gpg = s.solver;
  gpg.tolerance = 1e-8;
  gpg.constraint_tolerance = 1e-6;
  gpg.max_time = solver::Seconds(5.0);
  gpg.inner.max_time = solver::Seconds(5.0);
  gpg.max_iterations = 50;
  gpg.inner.max_iterations = 5000;

  OnlineLearnerOptions options;
  options.problem.learned = {headway};
  options.problem.observations = static_cast<int>(gap_errors.size());
  options.problem.regularization = 1e-8;
  options.solver.tolerance = 1e-7;
  options.solver.constraint_tolerance = 1e-6;
  options.solver.max_iterations = 40;
  options.solver.inner.max_iterations = 20000;
  options.solver.max_time = solver::Seconds(20.0);
  options.solver.inner.max_time = solver::Seconds(20.0);
  game::GpgProblem game_problem(s.game);
  OnlineLearner learner(game_problem.shared_definition(), game_problem.shared_layout(), options);
  OnlineLearner::Update update;
  for (double gap_error : gap_errors) {
    std::vector<Eigen::Vector4d> states = s.initial_states;
    states[1][0] = -gap_error;  // yellow at px = −gap_error: the headway is off by gap_error
    states[0][0] = 25.0;        // red far ahead in its lane: no interaction
    const Observation o = observe(s, states, belief, truth, gpg);
    ASSERT_LT(std::abs(o.applied_first_inputs[2]), 1.9) << "yellow's first input saturated";
    update = learner.observe(o, belief);
  }
  ASSERT_TRUE(update.updated);
  std::printf(
      "[learn] N=%d L=%zu: headway weight %.6g (truth %.6g, start %.6g), residual %.3e, %s, "
      "%d outer, %d inner, %.1f ms\n",
      horizon, gap_errors.size(), update.theta[headway], truth[headway], belief[headway],
      update.residual, std::string(solver::to_string(update.stats.status)).c_str(),
      update.stats.outer_iterations, update.stats.inner.iterations,
      update.stats.elapsed.count() * 1e3);
  EXPECT_EQ(update.stats.status, solver::SolverStatus::Converged);
  EXPECT_NEAR(update.theta[headway], truth[headway], 0.01 * truth[headway]);
  EXPECT_LT(update.residual, 1e-3);
}

// Pinning: the multipliers of constraints inactive by more than the threshold are
// held at zero by their box (and set to zero in z); a later call with a higher
// threshold frees them again.
TEST(KktLearningProblem, PinsTheMultipliersOfInactiveConstraintsOnly) {
  const scenario::Scenario s = merging();
  game::GpgProblem game_problem(s.game);
  KktLearningProblem problem(game_problem.shared_definition(), game_problem.shared_layout(),
                             s.learning->problem);
  const Observation o = colliding_observation(s);
  problem.set_data(s.game.parameter_values(), {&o});
  Vec z = problem.warm_start(true);
  // One observation: z = (θ, u_rest, μ, μb), the multipliers last.
  const Index n = game_problem.dimensions().n, m = game_problem.dimensions().m;
  const Index first_multiplier = problem.dimensions().n - (m + n);
  z.tail(m + n).setConstant(0.3);
  const Vec before = z;
  // The constraint values at z: h from the ALM group's feasibility rows (s·h ≥ 0).
  Vec c(problem.dimensions().m), none(0);
  problem.eval_f_g_h(z, c, none);
  const double scale = s.learning->problem.constraint_scale;
  // 3.0 splits them: acceleration bounds have hb = (2 − a)(a + 2) up to 4, steering
  // bounds at most 0.25, road constraints a few metres.
  constexpr double threshold = 3.0;
  const int pinned = problem.pin_inactive_multipliers(z, threshold);
  int expected = 0;
  for (Index i = 0; i < m; ++i) {
    const double h = c[m + n + i] / scale;
    const Index k = first_multiplier + i;
    if (h > threshold) {
      ++expected;
      EXPECT_EQ(z[k], 0.0) << "road multiplier " << i << " (h = " << h << ")";
      EXPECT_EQ(problem.variable_bounds().upper[k], 0.0);
    } else {
      EXPECT_EQ(z[k], before[k]);
      EXPECT_EQ(problem.variable_bounds().upper[k], std::numeric_limits<double>::infinity());
    }
  }
  for (Index i = 0; i < n; ++i) {
    // hb from the complementarity rows: c = s·μb·hb with μb = 0.3.
    const double hb = c[m + i] / (scale * 0.3);
    const Index k = first_multiplier + m + i;
    if (hb > threshold) {
      ++expected;
      EXPECT_EQ(z[k], 0.0) << "bound multiplier " << i;
    } else {
      EXPECT_EQ(z[k], before[k]) << "bound multiplier " << i << " (hb = " << hb << ")";
    }
  }
  EXPECT_EQ(pinned, expected);
  EXPECT_GT(pinned, 0);
  EXPECT_LT(pinned, m + n);
  // A threshold above every constraint value frees them all.
  EXPECT_EQ(problem.pin_inactive_multipliers(z, 1e9), 0);
  for (Index k = first_multiplier; k < first_multiplier + m + n; ++k)
    EXPECT_EQ(problem.variable_bounds().upper[k], std::numeric_limits<double>::infinity());
}

TEST(OnlineLearner, RecoversAnIdentifiableParameterFromOneObservation) {
  expect_recovery(5, {-0.2});
}

TEST(OnlineLearner, RecoversAnIdentifiableParameterFromTwoObservations) {
  expect_recovery(3, {-0.2, 0.15});
}

}  // namespace
}  // namespace gpgstack::learning
