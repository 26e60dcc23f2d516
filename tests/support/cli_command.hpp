// The ctrlbench command run in-process, as a test calls it: its exit code and what it printed.
#pragma once

#include <string>
#include <vector>

namespace ctrlbench::test {

struct CommandResult {
  int code;
  std::string out, err;
};

CommandResult ctrlbench_command(const std::vector<std::string>& args);

}  // namespace ctrlbench::test
