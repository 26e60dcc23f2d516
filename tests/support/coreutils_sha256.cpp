#include "support/coreutils_sha256.hpp"

#include <cstdio>

namespace ctrlbench::test {

std::string coreutils_sha256(const std::filesystem::path& file) {
  FILE* pipe = popen(("sha256sum '" + file.string() + "'").c_str(), "r");
  if (pipe == nullptr) return "";
  char buffer[65] = {};
  const std::size_t read = std::fread(buffer, 1, 64, pipe);
  pclose(pipe);
  return read == 64 ? std::string(buffer, 64) : std::string();
}

}  // namespace ctrlbench::test
