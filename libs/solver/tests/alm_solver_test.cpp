#include "gpgstack/solver/alm_solver.hpp"
#include "gpgstack/solver/test_problems/test_problems.hpp"
#include "solve_report.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>
#include <vector>

namespace gpgstack::solver {
namespace {

using namespace test_problems;

AlmSolver::Options tight() {
  AlmSolver::Options options;
  options.tolerance = 1e-9;
  options.constraint_tolerance = 1e-9;
  options.inner.max_iterations = 5000;
  return options;
}

TEST(AlmSolver, HockSchittkowski71) {
  Hs071 problem;
  AlmIterate it{.x = Hs071::start()};
  AlmSolver solver(tight());
  const AlmStats stats = solver.solve(problem, it);
  testing::report("hs071", stats);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  EXPECT_NEAR(stats.objective, Hs071::optimal_objective, 1e-6);
  EXPECT_LT((it.x - Hs071::solution()).lpNorm<Eigen::Infinity>(), 1e-6);
  Vec g(2);
  problem.eval_g(it.x, g);
  EXPECT_GE(g[0], 25.0 - 1e-8);
  EXPECT_NEAR(g[1], 40.0, 1e-8);
  EXPECT_EQ(it.x[0], 1.0);  // the active bound x₁ ≥ 1 holds exactly
  // Multipliers of the KKT point: ŷ ≤ 0 for the active lower-bounded inequality.
  EXPECT_LT(it.y[0], 0.0);
}

TEST(AlmSolver, WarmStartFromTheSolutionNeedsOneOuterIteration) {
  Hs071 problem;
  AlmIterate it{.x = Hs071::start()};
  AlmSolver solver(tight());
  const AlmStats cold = solver.solve(problem, it);
  ASSERT_EQ(cold.status, SolverStatus::Converged);
  solver.options().initial_tolerance = 1e-9;  // a warm start is already accurate
  const AlmStats warm = solver.solve(problem, it);
  testing::report("hs071 warm", warm);
  ASSERT_EQ(warm.status, SolverStatus::Converged);
  EXPECT_EQ(warm.outer_iterations, 1);
  EXPECT_LT(warm.inner.iterations, cold.inner.iterations);
  EXPECT_NEAR(warm.objective, Hs071::optimal_objective, 1e-6);
}

// The exact solution of a strictly convex QP given its active set: Eigen solves the
// KKT system with the active bounds fixed; the result is the unique optimum iff the
// free variables lie inside the box and the bound multipliers have the right sign.
struct ExactQpSolution {
  Vec x, lambda;
  bool kkt_holds = false;
};

ExactQpSolution solve_kkt(const ConvexQp& qp, const Vec& guess) {
  const Box& box = qp.variable_bounds();
  const Index n = guess.size(), k = qp.E().rows();
  std::vector<Index> free;
  Vec x = guess;
  for (Index i = 0; i < n; ++i) {
    if (guess[i] <= box.lower[i] + 1e-7)
      x[i] = box.lower[i];
    else if (guess[i] >= box.upper[i] - 1e-7)
      x[i] = box.upper[i];
    else
      free.push_back(i);
  }
  const Index nf = static_cast<Index>(free.size());
  Mat kkt = Mat::Zero(nf + k, nf + k);
  Vec rhs(nf + k);
  // Contributions of the fixed (active) components: the full products minus the free part.
  const Vec qx_fixed = qp.Q() * x, ex_fixed = qp.E() * x;
  for (Index a = 0; a < nf; ++a) {
    for (Index b = 0; b < nf; ++b) kkt(a, b) = qp.Q()(free[a], free[b]);
    for (Index r = 0; r < k; ++r) kkt(a, nf + r) = kkt(nf + r, a) = qp.E()(r, free[a]);
    double q_free = 0;
    for (Index b = 0; b < nf; ++b) q_free += qp.Q()(free[a], free[b]) * x[free[b]];
    rhs[a] = -qp.c()[free[a]] - (qx_fixed[free[a]] - q_free);
  }
  for (Index r = 0; r < k; ++r) {
    double e_free = 0;
    for (Index b = 0; b < nf; ++b) e_free += qp.E()(r, free[b]) * x[free[b]];
    rhs[nf + r] = qp.b()[r] - (ex_fixed[r] - e_free);
  }
  const Vec sol = kkt.fullPivLu().solve(rhs);
  ExactQpSolution out;
  out.x = x;
  for (Index a = 0; a < nf; ++a) out.x[free[a]] = sol[a];
  out.lambda = sol.tail(k);
  const Vec r = qp.Q() * out.x + qp.c() + qp.E().transpose() * out.lambda;
  out.kkt_holds = true;
  for (Index i = 0; i < n; ++i) {
    if (out.x[i] < box.lower[i] - 1e-12 || out.x[i] > box.upper[i] + 1e-12) out.kkt_holds = false;
    if (out.x[i] == box.lower[i] && r[i] < -1e-9) out.kkt_holds = false;
    if (out.x[i] == box.upper[i] && r[i] > 1e-9) out.kkt_holds = false;
  }
  for (Index a = 0; a < nf; ++a)
    if (std::abs(r[free[a]]) > 1e-9) out.kkt_holds = false;
  return out;
}

TEST(AlmSolver, RandomConvexQpMatchesTheExactKktSolution) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ConvexQp qp(20, 5, seed, EqualityHandling::Alm);
    AlmIterate it{.x = Vec::Zero(20)};
    AlmSolver solver(tight());
    const AlmStats stats = solver.solve(qp, it);
    testing::report("qp 20x5 alm seed " + std::to_string(seed), stats);
    ASSERT_EQ(stats.status, SolverStatus::Converged);
    const ExactQpSolution exact = solve_kkt(qp, it.x);
    ASSERT_TRUE(exact.kkt_holds) << "active set found by the solver is not optimal";
    const Index active = (exact.x.array().abs() == 1.0).count();
    EXPECT_GT(active, 0) << "the test should exercise active bounds";
    EXPECT_LT((it.x - exact.x).lpNorm<Eigen::Infinity>(), 1e-7);
    // ALM multipliers are those of the equalities: y = λ.
    EXPECT_LT((it.y - exact.lambda).lpNorm<Eigen::Infinity>(), 1e-5);
  }
}

TEST(AlmSolver, EqualitiesInTheQuadraticPenaltyGroupReachFeasibility) {
  ConvexQp qp(20, 5, 1, EqualityHandling::QuadraticPenalty);
  ConvexQp reference(20, 5, 1, EqualityHandling::Alm);
  AlmIterate ref_it{.x = Vec::Zero(20)};
  ASSERT_EQ(AlmSolver(tight()).solve(reference, ref_it).status, SolverStatus::Converged);
  const ExactQpSolution exact = solve_kkt(reference, ref_it.x);
  ASSERT_TRUE(exact.kkt_holds);

  // A pure penalty drives Σ₂ to ~‖λ‖/δ, and the inner problems' conditioning with
  // it: ask for the accuracy such a method can give.
  AlmSolver::Options options = tight();
  options.tolerance = 1e-6;
  options.constraint_tolerance = 1e-5;
  options.quadratic_penalty.max_penalty = 1e12;
  AlmIterate it{.x = Vec::Zero(20)};
  const AlmStats stats = AlmSolver(options).solve(qp, it);
  testing::report("qp 20x5 penalty", stats);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  EXPECT_LE(stats.delta_penalty, 1e-5);
  EXPECT_GT(stats.max_sigma_penalty, 1e4);  // a pure penalty needs large weights
  // Without multipliers the penalized optimum is off by O(‖λ‖/Σ₂), within δ's reach.
  EXPECT_LT((it.x - exact.x).lpNorm<Eigen::Infinity>(), 1e-4);
  // The constraint residual, scaled by the weights, recovers the multipliers: Σ₂∘h ≈ λ.
  Vec h(5);
  qp.eval_h(it.x, h);
  EXPECT_LT((it.sigma_penalty.cwiseProduct(h) - exact.lambda).lpNorm<Eigen::Infinity>(),
            1e-2 * std::max(1.0, exact.lambda.lpNorm<Eigen::Infinity>()));
}

TEST(AlmSolver, InfeasibleProblemIsReportedNotLoopedOn) {
  for (EqualityHandling handling : {EqualityHandling::Alm, EqualityHandling::QuadraticPenalty}) {
    InfeasibleBox problem(handling);
    AlmIterate it{.x = Vec::Zero(2)};
    AlmSolver solver;  // defaults: Σ ×10 from 1 up to 1e9
    const AlmStats stats = solver.solve(problem, it);
    testing::report(handling == EqualityHandling::Alm ? "infeasible alm" : "infeasible penalty",
                    stats);
    EXPECT_EQ(stats.status, SolverStatus::Infeasible);
    EXPECT_LE(stats.outer_iterations, 15);
    EXPECT_NEAR(std::max(stats.delta, stats.delta_penalty), 1.0, 1e-6);  // x = (1, 1)
    EXPECT_LT((it.x - Vec::Ones(2)).norm(), 1e-6);
  }
}

// A stalled violation is the verdict long before the penalties reach their cap;
// a feasible problem whose violation shrinks with its penalties is not affected.
TEST(AlmSolver, StalledViolationIsReportedEarly) {
  for (EqualityHandling handling : {EqualityHandling::Alm, EqualityHandling::QuadraticPenalty}) {
    InfeasibleBox problem(handling);
    AlmIterate capped_it{.x = Vec::Zero(2)}, stalled_it{.x = Vec::Zero(2)};
    const AlmStats capped = AlmSolver().solve(problem, capped_it);
    AlmSolver::Options options;
    options.stall_iterations = 2;
    const AlmStats stalled = AlmSolver(options).solve(problem, stalled_it);
    EXPECT_EQ(stalled.status, SolverStatus::Infeasible);
    EXPECT_TRUE(stalled.stalled);
    EXPECT_FALSE(capped.stalled);
    EXPECT_EQ(stalled.outer_iterations, 3);  // the first, then two that did not halve it
    EXPECT_LT(stalled.outer_iterations, capped.outer_iterations);
    EXPECT_LT(stalled.max_sigma + stalled.max_sigma_penalty, 1e9);  // far from the cap
  }
  ConvexQp qp(20, 5, 1, EqualityHandling::QuadraticPenalty);
  AlmIterate it{.x = Vec::Zero(20)};
  AlmSolver::Options options;
  options.stall_iterations = 2;
  EXPECT_EQ(AlmSolver(options).solve(qp, it).status, SolverStatus::Converged);
  options.stall_iterations = AlmSolver::Options::kMaxStallIterations + 1;
  EXPECT_NE(options.check().find("alm.stall_iterations"), std::string::npos) << options.check();
}

TEST(AlmSolver, NanFromTheUsersFunctionEndsWithNotFinite) {
  NanProblem problem(NanProblem::Kind::AlwaysNan);
  AlmIterate it{.x = Vec::Constant(1, 1.0)};
  const AlmStats stats = AlmSolver().solve(problem, it);
  EXPECT_EQ(stats.status, SolverStatus::NotFinite);
  EXPECT_EQ(stats.outer_iterations, 1);
}

TEST(AlmSolver, UnconstrainedProblemIsOneInnerSolve) {
  Rosenbrock problem(3);
  AlmIterate it{.x = problem.start()};
  AlmSolver::Options options;
  options.tolerance = 1e-8;
  options.inner.max_iterations = 1000;
  const AlmStats stats = AlmSolver(options).solve(problem, it);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  EXPECT_EQ(stats.outer_iterations, 1);
  EXPECT_EQ(stats.delta, 0.0);
  EXPECT_LT((it.x - Vec::Ones(3)).norm(), 1e-6);
}

TEST(AlmSolver, TimeLimitIsHonoured) {
  ConvexQp qp(200, 50, 4, EqualityHandling::Alm);
  AlmIterate it{.x = Vec::Zero(200)};
  AlmSolver::Options options = tight();
  options.inner.max_iterations = 1'000'000;
  options.max_time = std::chrono::microseconds(300);
  const AlmStats stats = AlmSolver(options).solve(qp, it);
  EXPECT_EQ(stats.status, SolverStatus::TimeLimit);
  EXPECT_LT(stats.elapsed.count(), 0.5);
}

TEST(AlmSolver, BadWarmStartOrOptionsAreRejectedWithAClearMessage) {
  Hs071 problem;
  AlmSolver solver;
  auto message = [&](AlmIterate it) -> std::string {
    try {
      solver.solve(problem, it);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(message({.x = Vec::Zero(3)}).find("x has 3 components"), std::string::npos);
  EXPECT_NE(message({.x = Hs071::start(), .y = Vec::Zero(5)}).find("y has 5"), std::string::npos);
  EXPECT_NE(message({.x = Hs071::start(), .sigma = Eigen::Vector2d(1, -1)}).find("penalties"),
            std::string::npos);
  EXPECT_NE(message({.x = Eigen::Vector4d(1, std::nan(""), 1, 1)}).find("x is not finite"),
            std::string::npos);
  solver.options().constraint_tolerance = -1;
  EXPECT_NE(message({.x = Hs071::start()}).find("alm.constraint_tolerance = -1"),
            std::string::npos);
}

}  // namespace
}  // namespace gpgstack::solver

namespace gpgstack::solver {
namespace {

// The whole ALM call stops with exactly max_evaluations inner evaluations, and
// the same limit gives bit-identical multipliers, penalties and solutions.
TEST(AlmSolver, EvaluationLimitIsHonouredExactlyAndDeterministic) {
  for (const int limit : {1, 2, 9, 100, 777}) {
    ConvexQp qp(200, 50, 4, EqualityHandling::Alm);
    AlmSolver::Options options = tight();
    options.inner.max_iterations = 1'000'000;
    options.max_evaluations = limit;
    AlmIterate a{.x = Vec::Zero(200)}, b{.x = Vec::Zero(200)};
    const AlmStats first = AlmSolver(options).solve(qp, a);
    const AlmStats second = AlmSolver(options).solve(qp, b);
    ASSERT_EQ(first.status, SolverStatus::EvaluationLimit) << "limit " << limit;
    EXPECT_EQ(first.inner.evaluations(), limit);
    EXPECT_EQ(first.inner, second.inner);
    EXPECT_EQ(first.outer_iterations, second.outer_iterations);
    EXPECT_TRUE(a.x == b.x && a.y == b.y && a.sigma == b.sigma &&
                a.sigma_penalty == b.sigma_penalty)
        << "limit " << limit;
  }
}

// A per-inner-solve limit ends inner solves (counted as limit hits) without
// ending the ALM call.
TEST(AlmSolver, InnerEvaluationLimitCapsEachInnerSolve) {
  ConvexQp qp(200, 50, 4, EqualityHandling::Alm);
  AlmSolver::Options options = tight();
  options.inner.max_iterations = 1'000'000;
  options.inner.max_evaluations = 40;
  options.max_iterations = 6;
  AlmIterate it{.x = Vec::Zero(200)};
  const AlmStats stats = AlmSolver(options).solve(qp, it);
  EXPECT_EQ(stats.status, SolverStatus::MaxIterations);
  EXPECT_EQ(stats.outer_iterations, 6);
  EXPECT_EQ(stats.inner_limit_hits, 6);
  EXPECT_EQ(stats.inner.evaluations(), 6 * 40);
}

// Deterministic mode removes the wall-clock caps, so a call that the time cap
// would cut short runs to its evaluation limit instead.
TEST(AlmSolver, DeterministicModeReplacesTheTimeCapsByTheWorkLimits) {
  ConvexQp qp(200, 50, 4, EqualityHandling::Alm);
  AlmSolver::Options options = tight();
  options.inner.max_iterations = 1'000'000;
  options.max_time = std::chrono::microseconds(300);
  options.inner.max_time = std::chrono::microseconds(300);
  options.max_evaluations = 500;
  const AlmSolver::Options realtime = with_limit_mode(options, LimitMode::Realtime);
  EXPECT_EQ(realtime.max_time, options.max_time);
  EXPECT_EQ(realtime.inner.max_time, options.inner.max_time);
  const AlmSolver::Options deterministic = with_limit_mode(options, LimitMode::Deterministic);
  EXPECT_TRUE(std::isinf(deterministic.max_time.count()));
  EXPECT_TRUE(std::isinf(deterministic.inner.max_time.count()));
  EXPECT_EQ(deterministic.max_evaluations, 500);
  EXPECT_EQ(deterministic.check(), "");

  AlmIterate it{.x = Vec::Zero(200)};
  const AlmStats stats = AlmSolver(deterministic).solve(qp, it);
  EXPECT_EQ(stats.status, SolverStatus::EvaluationLimit);
  EXPECT_EQ(stats.inner.evaluations(), 500);
}

TEST(WorkCounters, AccumulateFieldByField) {
  WorkCounters a{.iterations = 1,
                 .objective_evaluations = 2,
                 .gradient_evaluations = 3,
                 .curvature_products = 4,
                 .step_size_backtracks = 5,
                 .linesearch_failures = 6,
                 .lbfgs_rejected = 7};
  PanocStats b;
  b.iterations = 10;
  b.objective_evaluations = 20;
  b.gradient_evaluations = 30;
  b.curvature_products = 40;
  b.step_size_backtracks = 50;
  b.linesearch_failures = 60;
  b.lbfgs_rejected = 70;
  a += b;
  EXPECT_EQ(a, (WorkCounters{11, 22, 33, 44, 55, 66, 77}));
  EXPECT_EQ(a.evaluations(), 22 + 33 + 44);
}

TEST(SolverNames, EveryEnumRoundTripsThroughItsTable) {
  for (const auto& [value, name] : kDirectionNames.entries) {
    EXPECT_EQ(to_string(value), name);
    EXPECT_EQ(parse_direction(name), value);
  }
  for (const auto& [value, name] : kStopCriterionNames.entries)
    EXPECT_EQ(parse_stop_criterion(to_string(value)), value);
  for (const auto& [value, name] : kSolverStatusNames.entries)
    EXPECT_EQ(parse_solver_status(to_string(value)), value);
  for (const auto& [value, name] : kLimitModeNames.entries)
    EXPECT_EQ(parse_limit_mode(to_string(value)), value);
  // The spellings of the scenario files (snake case), and nothing else.
  EXPECT_EQ(to_string(Direction::StructuredLbfgs), "structured_lbfgs");
  EXPECT_EQ(to_string(StopCriterion::FixedPointResidual), "fixed_point_residual");
  EXPECT_EQ(to_string(SolverStatus::EvaluationLimit), "evaluation_limit");
  EXPECT_EQ(to_string(SolverStatus::MaxIterations), "max_iterations");
  EXPECT_FALSE(parse_direction("structured-lbfgs").has_value());
  EXPECT_FALSE(parse_stop_criterion("approx-kkt").has_value());
  EXPECT_EQ(kDirectionNames.alternatives(), "lbfgs, structured_lbfgs or gauss_newton_cg");
  EXPECT_EQ(kLimitModeNames.alternatives(), "deterministic or realtime");
}

}  // namespace
}  // namespace gpgstack::solver
