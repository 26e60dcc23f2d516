// The machine a timing ran on, as a reader of the numbers needs it: the CPU model, the
// frequency governor (a "powersave" governor can double a latency), the kernel, and how many
// CPUs the process may run on (one: it is pinned already).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct MachineDescription {
  std::string cpu_model;  ///< /proc/cpuinfo's "model name"; "unknown" where it has none
  std::string governor;   ///< cpu0's cpufreq scaling governor; "not exposed" without cpufreq
  std::string kernel;     ///< uname's release
  int cpus_allowed = 0;   ///< CPUs in the process's affinity mask

  /// Whether the process may run on one CPU only (taskset, cgroups).
  bool pinned() const { return cpus_allowed == 1; }

  nlohmann::json to_json() const;
  /// "Intel(R) Xeon(R) ..., governor performance, Linux 6.1.0-18-amd64, 2 CPUs allowed".
  std::string text() const;
};

/// This machine, read from /proc, /sys and uname when asked.
MachineDescription describe_machine();

}  // namespace ctrlbench
