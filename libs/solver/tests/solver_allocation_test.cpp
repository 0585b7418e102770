// The solve loop must not touch the heap once the solver has seen the problem size:
// this binary counts every malloc (gpgstack_malloc_counter).
#include "gpgstack/solver/alm_solver.hpp"
#include "gpgstack/solver/test_problems/test_problems.hpp"

#include <gtest/gtest.h>

#include "malloc_counter.hpp"

namespace gpgstack::solver {
namespace {

using namespace test_problems;

void expect_allocation_free_second_solve(Problem& problem, const Vec& start,
                                         const AlmSolver::Options& options) {
  AlmSolver solver(options);
  AlmIterate it{.x = start};
  const AlmStats first = solver.solve(problem, it);  // warm-up: sizes the work storage
  ASSERT_NE(first.status, SolverStatus::NotFinite);
  it.x = start;
  it.y.setZero();
  it.sigma.setOnes();
  it.sigma_penalty.setOnes();
  const long before = gpgstack_allocation_count();
  const AlmStats second = solver.solve(problem, it);
  const long during = gpgstack_allocation_count() - before;
  EXPECT_EQ(second.status, first.status);
  EXPECT_GT(second.inner.iterations, 5);
  EXPECT_EQ(during, 0) << "heap allocations in a solve after warm-up";
}

TEST(SolverAllocation, CountingSeesEigenAndOperatorNew) {
  const long before = gpgstack_allocation_count();
  auto* p = new Vec(100);
  delete p;
  EXPECT_GE(gpgstack_allocation_count() - before, 2);  // the object and its storage
}

TEST(SolverAllocation, AlmWithBothConstraintGroupsAllocatesNothingAfterWarmUp) {
  AlmSolver::Options options;
  options.tolerance = 1e-8;
  options.constraint_tolerance = 1e-8;
  options.inner.max_iterations = 1000;

  Hs071 hs71;
  expect_allocation_free_second_solve(hs71, Hs071::start(), options);

  ConvexQp qp(30, 6, 5, EqualityHandling::QuadraticPenalty);
  AlmSolver::Options penalty_options = options;
  penalty_options.tolerance = 1e-6;
  penalty_options.constraint_tolerance = 1e-5;
  expect_allocation_free_second_solve(qp, Vec::Zero(30), penalty_options);

  Rosenbrock rosenbrock(8);
  expect_allocation_free_second_solve(rosenbrock, rosenbrock.start(), options);
}

}  // namespace
}  // namespace gpgstack::solver
