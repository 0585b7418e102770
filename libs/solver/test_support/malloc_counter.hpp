#pragma once
// Number of heap allocations (malloc, calloc, realloc, posix_memalign,
// aligned_alloc) made by this process so far. Link gpgstack_malloc_counter.
long gpgstack_allocation_count();
