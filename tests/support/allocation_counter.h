// Counts heap allocations, so a test can assert that a hot path (a step, an
// RHS evaluation, a table look-up) allocates nothing. Linking a test that
// calls AllocationCount() replaces the global operator new/delete of its
// binary with counting versions.
#pragma once

namespace sssp::testing {

/// Calls of operator new (any form) in this process so far.
long AllocationCount();

}  // namespace sssp::testing
