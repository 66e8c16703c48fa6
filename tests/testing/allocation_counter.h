#pragma once
// Counts heap allocations made by the current thread while a scope is
// active, to test that control-loop code does not allocate. The global
// operator new is replaced in allocation_counter.cc (linked into the tests
// that include this header).

#include <cstddef>

namespace kg::testing {

// Allocations by this thread since the process started.
std::size_t ThreadAllocations();

}  // namespace kg::testing
