#pragma once
#include <cstddef>

// Number of heap allocations (malloc, calloc, realloc, posix_memalign,
// aligned_alloc) made by this process so far. Link gpgstack_malloc_counter.
long gpgstack_allocation_count();

/// The largest of them in bytes since the last reset (or the start): for the tests
/// of readers that must not allocate what a lying length claims.
std::size_t gpgstack_largest_allocation();
void gpgstack_reset_largest_allocation();

/// Allocations made by the thread with kernel thread id `tid` (gettid) so far, or
/// −1 for a thread that has not allocated yet (or beyond the first 256 threads).
/// For the allocation tests of multi-threaded code (a planner's cycle and solve
/// threads inside a process whose DDS threads allocate as they please).
long gpgstack_thread_allocation_count(int tid);
