// Test support: every heap allocation of a test binary that links allocation_counter.cc is
// counted (it replaces the global operator new), so that a test can prove that a real-time path
// does not allocate.
#pragma once

namespace mmbench::testing {

// Heap allocations so far in this process.
long HeapAllocations();

}  // namespace mmbench::testing
