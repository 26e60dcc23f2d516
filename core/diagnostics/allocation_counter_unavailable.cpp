// The allocation counter of a program that cannot replace malloc: a Python extension module is
// loaded after the interpreter has bound malloc, so its own definitions would never be called.
// Nothing is counted and allocations_counted() says so (core/diagnostics/allocation_counter.hpp).
#include "core/diagnostics/allocation_counter.hpp"

namespace ctrlbench {

bool allocations_counted() { return false; }

std::size_t thread_allocations() { return 0; }

void start_counting_allocations() {}

std::size_t stop_counting_allocations() { return 0; }

AllocationCounter::AllocationCounter() = default;

AllocationCounter::~AllocationCounter() = default;

std::size_t AllocationCounter::count() const { return 0; }

}  // namespace ctrlbench
