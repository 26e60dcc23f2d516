#include "core/support/available_memory.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

namespace ctrlbench {
namespace {

constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20U;

/// The address space in use, from /proc/self/statm (its first field, in pages); 0 if unknown.
std::uintmax_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  std::uintmax_t pages = 0;
  if (!(statm >> pages)) return 0;
  return pages * static_cast<std::uintmax_t>(::sysconf(_SC_PAGESIZE));
}

/// MemAvailable of /proc/meminfo in bytes; the largest value if it is not there.
std::uintmax_t system_memory_available() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::string unit;
  std::uintmax_t kib = 0;
  while (meminfo >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024;
  }
  return std::numeric_limits<std::uintmax_t>::max();
}

}  // namespace

std::uintmax_t available_memory() {
  std::uintmax_t available = system_memory_available();
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::uintmax_t in_use = address_space_in_use();
    const auto cap = static_cast<std::uintmax_t>(limit.rlim_cur);
    available = std::min(available, cap > in_use ? cap - in_use : 0);
  }
  return available;
}

void require_available_memory(std::uintmax_t bytes, const std::string& what,
                              const std::string& task) {
  const std::uintmax_t available = available_memory();
  if (bytes <= available) return;
  throw OutOfMemoryError(fmt::format(
      "{}: out of memory: {} takes up to {} MiB, and this process may allocate {} MiB more "
      "(the least of ulimit -v and the system's available memory); the limits are in "
      "docs/hardening.md",
      what, task, (bytes + kMiB - 1) / kMiB, available / kMiB));
}

}  // namespace ctrlbench
