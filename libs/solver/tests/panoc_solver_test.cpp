#include "gpgstack/solver/panoc_solver.hpp"
#include "gpgstack/solver/augmented_lagrangian.hpp"
#include "gpgstack/solver/test_problems/test_problems.hpp"
#include "solve_report.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace gpgstack::solver {
namespace {

using namespace test_problems;

// PANOC on a problem without constraints: the augmented Lagrangian with m = p = 0 is f.
struct Unconstrained {
  explicit Unconstrained(Problem& problem) { objective.bind(problem, empty, empty, empty); }
  Vec empty;
  AugmentedLagrangian objective;
};

PanocSolver::Options long_run() {
  PanocSolver::Options options;
  options.max_iterations = 2000;
  return options;
}

TEST(PanocSolver, RosenbrockReachesTheKnownOptimum) {
  for (Index n : {2, 10}) {
    Rosenbrock problem(n);
    Unconstrained wrap(problem);
    Vec x = problem.start();
    PanocSolver solver(long_run());
    const PanocStats stats = solver.solve(wrap.objective, x);
    testing::report("rosenbrock n=" + std::to_string(n), stats);
    ASSERT_EQ(stats.status, SolverStatus::Converged);
    EXPECT_LE(stats.epsilon, 1e-8);
    EXPECT_LT((x - Vec::Ones(n)).lpNorm<Eigen::Infinity>(), 1e-6);
    EXPECT_LT(problem.eval_f(x), 1e-12);
  }
}

TEST(PanocSolver, EveryStopCriterionConverges) {
  for (StopCriterion criterion : {StopCriterion::ApproxKKT, StopCriterion::FixedPointResidual,
                                  StopCriterion::ProjectedGradient}) {
    Rosenbrock problem(4);
    Unconstrained wrap(problem);
    Vec x = problem.start();
    PanocSolver::Options options = long_run();
    options.stop_criterion = criterion;
    PanocSolver solver(options);
    const PanocStats stats = solver.solve(wrap.objective, x);
    testing::report("rosenbrock n=4 " + std::string(to_string(criterion)), stats);
    ASSERT_EQ(stats.status, SolverStatus::Converged) << to_string(criterion);
    EXPECT_LT((x - Vec::Ones(4)).lpNorm<Eigen::Infinity>(), 1e-6) << to_string(criterion);
  }
}

// Rosenbrock on [−2, 0.5]²: the box cuts off x = (1, 1). The optimum is (0.5, 0.25),
// f = 0.25, with x₁ on its upper bound (∂f/∂x₁ = −1 < 0 there) and x₂ interior.
TEST(PanocSolver, OptimumOnABoundIsHitExactly) {
  Rosenbrock problem(2, -2.0, 0.5);
  Unconstrained wrap(problem);
  Vec x = problem.start();
  PanocSolver solver(long_run());
  const PanocStats stats = solver.solve(wrap.objective, x);
  testing::report("rosenbrock box [-2,0.5]", stats);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  EXPECT_EQ(x[0], 0.5);  // exactly on the bound: the projection puts it there
  EXPECT_NEAR(x[1], 0.25, 1e-9);
  EXPECT_NEAR(problem.eval_f(x), 0.25, 1e-12);
}

TEST(PanocSolver, DenseQpWithManyActiveBoundsFindsTheBuiltInOptimum) {
  BoundActiveQp problem(30, 11);
  Unconstrained wrap(problem);
  Vec x = Vec::Zero(30);
  PanocSolver solver(long_run());
  const PanocStats stats = solver.solve(wrap.objective, x);
  testing::report("bound-active qp n=30", stats);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  for (Index i = 0; i < 30; ++i) {
    if (i % 3 == 2)
      EXPECT_NEAR(x[i], problem.solution()[i], 1e-7) << i;
    else
      EXPECT_EQ(x[i], problem.solution()[i]) << "active bound " << i << " not hit exactly";
  }
}

TEST(PanocSolver, NanOnPartOfTheBoxIsAvoidedByShorterSteps) {
  NanProblem problem(NanProblem::Kind::PartialDomain);
  Unconstrained wrap(problem);
  Vec x = Vec::Zero(1);
  PanocSolver solver(long_run());
  const PanocStats stats = solver.solve(wrap.objective, x);
  testing::report("nan on x > 2", stats);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  EXPECT_NEAR(x[0], NanProblem::partial_domain_solution(), 1e-8);
  EXPECT_NEAR(stats.objective, NanProblem::partial_domain_objective(), 1e-12);
  EXPECT_GT(stats.step_size_backtracks, 0);
}

// ψ is NaN just outside the box and the start sits next to the bound with the
// gradient pointing out: the Lipschitz probe must stay inside the box.
TEST(PanocSolver, FunctionUndefinedOutsideTheBoxIsNeverEvaluatedThere) {
  for (double start : {1e-7, 0.0, 3.0}) {
    NanProblem problem(NanProblem::Kind::NanOutsideBox);
    Unconstrained wrap(problem);
    Vec x = Vec::Constant(1, start);
    PanocSolver solver(long_run());
    const PanocStats stats = solver.solve(wrap.objective, x);
    testing::report("nan outside box, x0=" + std::to_string(start), stats);
    ASSERT_EQ(stats.status, SolverStatus::Converged) << "start " << start;
    EXPECT_EQ(x[0], 0.0);
  }
}

TEST(PanocSolver, NanEverywhereStopsAtOnceWithNotFinite) {
  for (NanProblem::Kind kind : {NanProblem::Kind::AlwaysNan, NanProblem::Kind::NanGradient}) {
    NanProblem problem(kind);
    Unconstrained wrap(problem);
    Vec x = Vec::Constant(1, 1.0);
    PanocSolver solver;
    const PanocStats stats = solver.solve(wrap.objective, x);
    testing::report("nan everywhere", stats);
    EXPECT_EQ(stats.status, SolverStatus::NotFinite);
    EXPECT_LE(stats.iterations, 1);
    EXPECT_TRUE(x.allFinite());
  }
}

TEST(PanocSolver, StopsOnIterationAndTimeLimits) {
  Rosenbrock problem(200);
  Unconstrained wrap(problem);
  Vec x = problem.start();
  PanocSolver::Options options;
  options.max_iterations = 3;
  PanocSolver solver(options);
  PanocStats stats = solver.solve(wrap.objective, x);
  EXPECT_EQ(stats.status, SolverStatus::MaxIterations);
  EXPECT_EQ(stats.iterations, 3);

  x = problem.start();
  options.max_iterations = 1'000'000;
  options.max_time = std::chrono::microseconds(200);
  solver.options() = options;
  stats = solver.solve(wrap.objective, x);
  EXPECT_EQ(stats.status, SolverStatus::TimeLimit);
  EXPECT_LT(stats.elapsed.count(), 0.5);  // bounded: not a hang (generous for a loaded machine)
}

TEST(PanocSolver, StartOutsideTheBoxIsProjected) {
  Rosenbrock problem(2, -2.0, 2.0);
  Unconstrained wrap(problem);
  Vec x = Eigen::Vector2d(50, -50);
  PanocSolver solver(long_run());
  const PanocStats stats = solver.solve(wrap.objective, x);
  ASSERT_EQ(stats.status, SolverStatus::Converged);
  EXPECT_LT((x - Vec::Ones(2)).norm(), 1e-6);
}

TEST(PanocSolver, BadInputIsRejectedWithAClearMessage) {
  Rosenbrock problem(2);
  Unconstrained wrap(problem);
  PanocSolver solver;
  Vec wrong_size = Vec::Zero(3);
  EXPECT_THROW(solver.solve(wrap.objective, wrong_size), std::invalid_argument);
  Vec nan_x = Eigen::Vector2d(0, std::numeric_limits<double>::quiet_NaN());
  try {
    solver.solve(wrap.objective, nan_x);
    FAIL() << "NaN start accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos);
  }
  PanocSolver::Options options;
  options.step_factor = 1.5;
  solver.options() = options;
  Vec x = Vec::Zero(2);
  try {
    solver.solve(wrap.objective, x);
    FAIL() << "step_factor 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("panoc.step_factor = 1.5"), std::string::npos);
  }
}

}  // namespace
}  // namespace gpgstack::solver

namespace gpgstack::solver {
namespace {

// Rescaling instead of flushing the L-BFGS pairs on step-size changes: same
// solutions (the NaN problem forces step-size changes).
TEST(PanocSolver, RescaledLbfgsReachesTheSameSolutions) {
  PanocSolver::Options options;
  options.max_iterations = 2000;
  options.rescale_lbfgs_on_step_change = true;
  {
    Rosenbrock problem(10);
    Unconstrained wrap(problem);
    Vec x = problem.start();
    const PanocStats stats = PanocSolver(options).solve(wrap.objective, x);
    ASSERT_EQ(stats.status, SolverStatus::Converged);
    EXPECT_LT((x - Vec::Ones(10)).lpNorm<Eigen::Infinity>(), 1e-6);
  }
  {
    NanProblem problem(NanProblem::Kind::PartialDomain);
    Unconstrained wrap(problem);
    Vec x = Vec::Zero(1);
    const PanocStats stats = PanocSolver(options).solve(wrap.objective, x);
    ASSERT_EQ(stats.status, SolverStatus::Converged);
    EXPECT_GT(stats.step_size_backtracks, 0);
    EXPECT_NEAR(x[0], NanProblem::partial_domain_solution(), 1e-8);
  }
}

// Another direction on problems whose solutions are known: Rosenbrock n = 10 (to
// 1e-6), Rosenbrock with the optimum on a bound (hit exactly) and the QP with 20
// active bounds (to 1e-7). Returns the iterations on Rosenbrock n = 10.
int expect_known_solutions(const PanocSolver::Options& options, const std::string& label) {
  int iterations = 0;
  {
    Rosenbrock problem(10);
    Unconstrained wrap(problem);
    Vec x = problem.start();
    const PanocStats stats = PanocSolver(options).solve(wrap.objective, x);
    testing::report(label + " rosenbrock n=10", stats);
    EXPECT_EQ(stats.status, SolverStatus::Converged);
    EXPECT_LT((x - Vec::Ones(10)).lpNorm<Eigen::Infinity>(), 1e-6);
    iterations = stats.iterations;
  }
  {
    Rosenbrock problem(2, -2.0, 0.5);
    Unconstrained wrap(problem);
    Vec x = problem.start();
    const PanocStats stats = PanocSolver(options).solve(wrap.objective, x);
    testing::report(label + " rosenbrock box", stats);
    EXPECT_EQ(stats.status, SolverStatus::Converged);
    EXPECT_EQ(x[0], 0.5);
    EXPECT_NEAR(x[1], 0.25, 1e-9);
  }
  {
    BoundActiveQp problem(30, 11);
    Unconstrained wrap(problem);
    Vec x = Vec::Zero(30);
    const PanocStats stats = PanocSolver(options).solve(wrap.objective, x);
    testing::report(label + " bound-active qp", stats);
    EXPECT_EQ(stats.status, SolverStatus::Converged);
    EXPECT_LT((x - problem.solution()).lpNorm<Eigen::Infinity>(), 1e-7);
  }
  return iterations;
}

TEST(PanocSolver, StructuredDirectionReachesTheSameSolutions) {
  PanocSolver::Options options = long_run();
  options.direction = Direction::StructuredLbfgs;
  expect_known_solutions(options, "structured");
}

// Gauss–Newton CG: the same solutions in fewer iterations than L-BFGS needs, and a
// clear error where no curvature is provided.
TEST(PanocSolver, GaussNewtonCgReachesTheSameSolutionsInFewIterations) {
  PanocSolver::Options options = long_run();
  options.direction = Direction::GaussNewtonCg;
  options.cg_tolerance = 1e-3;
  const int gauss_newton = expect_known_solutions(options, "gauss-newton");
  const int lbfgs = expect_known_solutions(long_run(), "lbfgs");
  EXPECT_LT(gauss_newton, lbfgs);
  {
    Hs071 problem;  // no Gauss–Newton products
    Vec y = Vec::Zero(2), sigma = Vec::Ones(2), none;
    AugmentedLagrangian lagrangian;
    lagrangian.bind(problem, y, sigma, none);
    Vec x = Hs071::start();
    EXPECT_THROW(PanocSolver(options).solve(lagrangian, x), std::invalid_argument);
  }
}

}  // namespace
}  // namespace gpgstack::solver

namespace gpgstack::solver {
namespace {

// The evaluation limit is a hard cap: a call that runs out stops with exactly
// max_evaluations evaluations, for every direction and stop criterion, and hands
// back a point no worse than the start.
TEST(PanocSolver, EvaluationLimitIsHonouredExactly) {
  for (const auto& [direction, name] : kDirectionNames.entries)
    for (const auto& [criterion, criterion_name] : kStopCriterionNames.entries)
      for (const int limit : {1, 2, 3, 4, 7, 20, 63, 200}) {
        Rosenbrock problem(50);
        Unconstrained wrap(problem);
        Vec x = problem.start();
        PanocSolver::Options options = long_run();
        options.direction = direction;
        options.stop_criterion = criterion;
        options.max_evaluations = limit;
        const PanocStats stats = PanocSolver(options).solve(wrap.objective, x);
        const std::string where = std::string(name) + " " + std::string(criterion_name) +
                                  " limit " + std::to_string(limit);
        ASSERT_EQ(stats.status, SolverStatus::EvaluationLimit) << where;
        EXPECT_EQ(stats.evaluations(), limit) << where;
        ASSERT_TRUE(x.allFinite()) << where;
        EXPECT_LE(problem.eval_f(x), problem.eval_f(problem.start())) << where;
        EXPECT_EQ(stats.objective, problem.eval_f(x)) << where;
      }
}

// The same limit gives the same iterates, bit for bit, whether the solver object
// is fresh or reused; a limit that is not reached changes nothing.
TEST(PanocSolver, EvaluationLimitIsDeterministic) {
  for (const auto& [direction, name] : kDirectionNames.entries) {
    Rosenbrock problem(50);
    Unconstrained wrap(problem);
    PanocSolver::Options options = long_run();
    options.direction = direction;
    options.max_evaluations = 150;
    PanocSolver reused(options);
    Vec a = problem.start(), b = problem.start(), c = problem.start();
    const PanocStats first = PanocSolver(options).solve(wrap.objective, a);
    reused.solve(wrap.objective, c);  // leaves state behind
    c = problem.start();
    const PanocStats second = reused.solve(wrap.objective, c);
    EXPECT_EQ(first.status, SolverStatus::EvaluationLimit) << name;
    EXPECT_TRUE(a == c) << name;
    EXPECT_EQ(static_cast<const WorkCounters&>(first), static_cast<const WorkCounters&>(second))
        << name;

    options.max_evaluations = std::numeric_limits<int>::max();
    const PanocStats free_run = PanocSolver(options).solve(wrap.objective, b);
    ASSERT_EQ(free_run.status, SolverStatus::Converged) << name;
    Vec d = problem.start();
    options.max_evaluations = free_run.evaluations() + 1;
    const PanocStats capped = PanocSolver(options).solve(wrap.objective, d);
    EXPECT_EQ(capped.status, SolverStatus::Converged) << name;
    EXPECT_TRUE(b == d) << name;
  }
}

TEST(PanocSolver, OutOfRangeDampingAdaptationIsRejected) {
  PanocSolver::Options options;
  options.cg_damping_increase = 0.5;
  EXPECT_NE(options.check().find("panoc.cg_damping_increase"), std::string::npos)
      << options.check();
  options = {};
  options.cg_max_damping = options.cg_damping / 2;
  EXPECT_NE(options.check().find("panoc.cg_max_damping"), std::string::npos) << options.check();
}

TEST(PanocSolver, NonPositiveEvaluationLimitIsRejected) {
  PanocSolver::Options options;
  options.max_evaluations = 0;
  EXPECT_NE(options.check().find("panoc.max_evaluations"), std::string::npos) << options.check();
}

}  // namespace
}  // namespace gpgstack::solver
