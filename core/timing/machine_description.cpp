#include "core/timing/machine_description.hpp"

#include <fstream>

#include <fmt/format.h>
#include <sched.h>
#include <sys/utsname.h>

namespace ctrlbench {
namespace {

/// The first line of `file`, or `fallback` when it cannot be read.
std::string first_line(const char* file, const std::string& fallback) {
  std::ifstream in(file);
  std::string line;
  return std::getline(in, line) && !line.empty() ? line : fallback;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

}  // namespace

nlohmann::json MachineDescription::to_json() const {
  return {{"cpu_model", cpu_model},
          {"governor", governor},
          {"kernel", kernel},
          {"cpus_allowed", cpus_allowed}};
}

std::string MachineDescription::text() const {
  return fmt::format("{}, governor {}, Linux {}, {} CPU{} allowed", cpu_model, governor, kernel,
                     cpus_allowed, cpus_allowed == 1 ? "" : "s");
}

MachineDescription describe_machine() {
  MachineDescription machine;
  machine.cpu_model = cpu_model();
  machine.governor =
      first_line("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor", "not exposed");
  struct utsname name {};
  machine.kernel = ::uname(&name) == 0 ? name.release : "unknown";
  cpu_set_t set;
  CPU_ZERO(&set);
  machine.cpus_allowed = ::sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
  return machine;
}

}  // namespace ctrlbench
