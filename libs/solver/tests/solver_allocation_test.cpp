// The solve loop must not touch the heap once the solver has seen the problem size.
// This binary interposes glibc's malloc family (Eigen allocates with std::malloc,
// operator new ends in malloc too) and counts every call.
#include "gpgstack/solver/alm_solver.hpp"
#include "gpgstack/solver/test_problems/test_problems.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<long> allocations{0};
}

extern "C" {
void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
}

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
  const long before = allocations.load();
  const AlmStats second = solver.solve(problem, it);
  const long during = allocations.load() - before;
  EXPECT_EQ(second.status, first.status);
  EXPECT_GT(second.inner_iterations, 5);
  EXPECT_EQ(during, 0) << "heap allocations in a solve after warm-up";
}

TEST(SolverAllocation, CountingSeesEigenAndOperatorNew) {
  const long before = allocations.load();
  auto* p = new Vec(100);
  delete p;
  EXPECT_GE(allocations.load() - before, 2);  // the object and its storage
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
