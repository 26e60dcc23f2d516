// Counts heap allocations. Every program linked with ctrlbench's library (the ctrlbench command,
// the tests, the benchmarks) has malloc and its relatives (operator new, Eigen and std containers
// all end there) replaced by forwarders to glibc that count while counting is on, so a scope can
// prove that the code in it allocates nothing: the tests do it for every controller update and
// the ODE right-hand side, and `ctrlbench check-plugin` for a plugin's controllers. When counting
// is off the cost is one relaxed atomic load per allocation.
#pragma once

#include <cstddef>

namespace ctrlbench {

/// \brief Whether allocations are counted in this process: true where ctrlbench's allocator
/// replacement is linked into the program (the ctrlbench command, the tests, the benchmarks,
/// programs linking ctrlbench::library). False in the Python module: the interpreter has bound
/// malloc before it loads the module, so the counters below stay 0 there
/// (allocation_counter_unavailable.cpp), and what reads them reports "not counted".
bool allocations_counted();

/// Allocations the calling thread has made since it started: always counted, one thread-local
/// increment per allocation. The difference around a call is what that call allocated.
std::size_t thread_allocations();

/// Resets the count and starts counting allocations (all threads).
void start_counting_allocations();
/// Stops counting and returns the count since the last start.
std::size_t stop_counting_allocations();

class AllocationCounter {
 public:
  AllocationCounter();   ///< starts counting
  ~AllocationCounter();  ///< stops counting
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Allocations (malloc, calloc, realloc, aligned variants, operator new) since construction.
  std::size_t count() const;
};

}  // namespace ctrlbench
