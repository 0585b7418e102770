// Counts every heap allocation of the executable it is linked into, by interposing
// glibc's malloc family (Eigen allocates with std::malloc; operator new ends in
// malloc too). For the allocation tests only.
#include "malloc_counter.hpp"

#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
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
std::atomic<std::size_t> largest{0};

// Per-thread counts: a fixed table (no allocation inside malloc), one slot per
// thread claimed at its first allocation.
constexpr int kSlots = 256;
std::atomic<int> slot_tid[kSlots];
std::atomic<long> slot_count[kSlots];
std::atomic<int> slots_used{0};
thread_local int my_slot = -2;  // -2: not claimed yet; -1: table full

void count(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  std::size_t seen = largest.load(std::memory_order_relaxed);
  while (size > seen && !largest.compare_exchange_weak(seen, size, std::memory_order_relaxed)) {
  }
  if (my_slot == -2) {
    const int s = slots_used.fetch_add(1);
    my_slot = s < kSlots ? s : -1;
    if (my_slot >= 0) slot_tid[my_slot].store(static_cast<int>(syscall(SYS_gettid)));
  }
  if (my_slot >= 0) slot_count[my_slot].fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

long gpgstack_allocation_count() { return allocations.load(); }

std::size_t gpgstack_largest_allocation() { return largest.load(); }
void gpgstack_reset_largest_allocation() { largest.store(0); }

long gpgstack_thread_allocation_count(int tid) {
  const int used = std::min(slots_used.load(), kSlots);
  for (int s = 0; s < used; ++s)
    if (slot_tid[s].load() == tid) return slot_count[s].load();
  return -1;
}

extern "C" {
void* malloc(std::size_t size) {
  count(size);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count(n * size);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count(size);
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count(size);
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count(size);
  return __libc_memalign(alignment, size);
}
}
