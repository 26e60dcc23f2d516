// Locations of the shipped suites and the test data, and a fresh scratch directory per test.
#pragma once

#include <filesystem>
#include <string>

namespace ctrlbench::test {

std::filesystem::path source_path(const std::string& relative);  ///< under the repository root
std::filesystem::path data_path(const std::string& name);        ///< under tests/data
/// The whole content of a file, byte for byte ("" when it cannot be read).
std::string file_text(const std::filesystem::path& file);
/// An empty directory under the system temporary directory, unique per call.
std::filesystem::path scratch_directory(const std::string& label);

}  // namespace ctrlbench::test
