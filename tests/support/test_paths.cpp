#include "support/test_paths.hpp"

#include <atomic>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace ctrlbench::test {

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(CTRLBENCH_SOURCE_DIR) / relative;
}

std::filesystem::path data_path(const std::string& name) {
  return std::filesystem::path(CTRLBENCH_TEST_DATA_DIR) / name;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path scratch_directory(const std::string& label) {
  static std::atomic<int> counter{0};
  auto dir =
      std::filesystem::temp_directory_path() / ("ctrlbench-test-" + std::to_string(getpid()) + "-" +
                                                label + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ctrlbench::test
