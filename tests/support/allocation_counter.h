// Counts heap allocations per thread, for tests that prove a hot path allocates nothing.
// Linking handpick_test_allocation_counter replaces the global operator new/delete.
#pragma once

#include <cstddef>

namespace handpick::testing {

// operator new calls made by the calling thread since it started.
std::size_t AllocationsOnThisThread();

}  // namespace handpick::testing
