// What the process may still allocate, for tasks whose memory is known before they start. A
// task that would run out of it midway cannot always be undone safely (nlohmann::json's
// destructor allocates to free a large array), so it is refused first, with exit 1 and a
// message instead of an abort.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace ctrlbench {

/// \brief Not enough memory for a task whose size is known before it starts. It is not bad
/// input (exit 2): the same file may be read on a larger machine. The command line exits 1.
class OutOfMemoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief The least of the address-space limit (ulimit -v) less the address space in use, and
/// the memory the system reports available (MemAvailable); the largest value when neither is
/// known.
std::uintmax_t available_memory();

/// \brief Throws OutOfMemoryError("WHAT: out of memory: TASK takes up to N MiB, ...") when
/// `bytes` exceed available_memory().
void require_available_memory(std::uintmax_t bytes, const std::string& what,
                              const std::string& task);

}  // namespace ctrlbench
