// The timing's verdict text and the machine description it carries. The timings themselves,
// on updates of known cost, are in tests/plugins/timing_check.sh.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <thread>
#include <utility>

#include "core/timing/machine_description.hpp"
#include "core/timing/update_timing.hpp"

using namespace ctrlbench;

TEST_CASE("update timing: the verdict gives the margin to two significant figures", "[timing]") {
  UpdateTiming timing;
  timing.rate_hz = 1000.0;
  timing.max_rate_hz = 415e3;
  for (const auto& [margin, text] :
       {std::pair{4149.0, "4100x"}, {1.234, "1.2x"}, {12.5, "13x"}, {250000.0, "250000x"}}) {
    timing.margin = margin;
    CHECK_THAT(timing.verdict(), Catch::StartsWith(std::string("fits 1 kHz with ") + text));
  }
}

TEST_CASE("update timing: the machine is described from the kernel's own files", "[timing]") {
  const MachineDescription machine = describe_machine();
  std::ifstream release("/proc/sys/kernel/osrelease");
  std::string kernel;
  std::getline(release, kernel);
  CHECK(machine.kernel == kernel);
  CHECK(machine.cpus_allowed >= 1);
  CHECK(static_cast<unsigned>(machine.cpus_allowed) <= std::thread::hardware_concurrency());
  CHECK_FALSE(machine.cpu_model.empty());
  CHECK(machine.to_json().at("cpus_allowed") == machine.cpus_allowed);
}
