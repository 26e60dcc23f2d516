#include <csignal>
#include <iostream>

#include "app/app.hpp"

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, which every writer reports
  // with exit 1 and its file left as it was, instead of the process being killed mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return ctrlbench::cli::run_cli(args, std::cout, std::cerr);
}
