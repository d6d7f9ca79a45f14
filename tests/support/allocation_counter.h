// Test support: every heap allocation of a test binary that links allocation_counter.cc is
// counted, so that a test can prove that a real-time path does not allocate. Counted: malloc,
// calloc, realloc, reallocarray, memalign, aligned_alloc, posix_memalign, valloc, pvalloc and
// every form of operator new (sized, array, nothrow, aligned), from any library of the process
// (Eigen allocates with malloc). The binary defines those functions and forwards them to glibc's
// own (__libc_malloc ...); under a sanitizer that owns malloc (ASan, TSan, MSan, HWASan) it
// counts through the sanitizer's allocation hook instead.
#pragma once

namespace mmbench::testing {

// Heap allocations so far in this process.
long HeapAllocations();

}  // namespace mmbench::testing
