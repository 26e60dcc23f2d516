// One loaded plugin library: opened with dlopen(RTLD_NOW | RTLD_LOCAL), so every symbol is
// resolved at load time and none leaks into other plugins, and closed when the last owner
// (the registry entry or a controller it created) lets go.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/plugin/plugin_abi.hpp"

namespace ctrlbench {

/// \brief Throws InputError naming `file` unless it is a regular file under the plugin size
/// limit: "no such plugin file" when it is missing, "not a regular file (it is a FIFO)..." for a
/// device, FIFO or directory. Checked before dlopen, which would block on a FIFO.
void require_plugin_file(const std::filesystem::path& file);

/// The fields in which two build fingerprints differ, as "field: 'EIGEN_MAX_ALIGN_BYTES 64'
/// against 'EIGEN_MAX_ALIGN_BYTES 16'" (the plugin's first).
std::string fingerprint_differences(const std::string& plugin, const std::string& host);

class PluginLibrary {
 public:
  /// \brief Opens `file` and reads its descriptor. Throws InputError naming the file for a missing
  /// file, a file that is not a shared library, a library without the entry point, and an ABI
  /// version or build fingerprint other than this ctrlbench's.
  static std::shared_ptr<const PluginLibrary> open(const std::filesystem::path& file);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::filesystem::path& file() const { return file_; }
  const CtrlbenchPluginDescriptor& descriptor() const { return *descriptor_; }

 private:
  PluginLibrary(std::filesystem::path file, void* handle, const CtrlbenchPluginDescriptor* d)
      : file_(std::move(file)), handle_(handle), descriptor_(d) {}

  std::filesystem::path file_;
  void* handle_;
  const CtrlbenchPluginDescriptor* descriptor_;
};

}  // namespace ctrlbench
