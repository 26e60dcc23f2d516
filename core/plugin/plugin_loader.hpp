// Loads controller plugins into the one controller registry the built-ins are in, each
// controller under its own name with the library's path as its origin. A plugin is given as a
// path (relative to `base_directory`, the suite's folder or the working directory) or as a bare
// name looked up in the directories of CTRLBENCH_PLUGIN_PATH (NAME, libNAME.so, NAME.so).
// Before any controller of a library is registered, every one is created once: a name that
// clashes with a registered controller, or a factory that throws, refuses the whole library.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ctrlbench {

/// Appended to "unknown controller": the usual cause is a plugin's controller whose plugin was
/// not loaded.
inline constexpr const char* kUnknownControllerHint =
    "; a plugin's controller needs its plugin loaded: --plugin FILE, the suite's \"plugins\" "
    "list, or a name found in CTRLBENCH_PLUGIN_PATH (docs/plugins.md)";

struct LoadedPlugin {
  std::filesystem::path file;  ///< canonical path
  std::string sha256;          ///< of the file's bytes
  std::vector<std::string> controllers;
  std::string build_type;  ///< as the plugin's descriptor states it
  std::string build_flags;
  bool optimized = true;  ///< false: compiled without optimisation, its timings mislead
};

/// \brief The file a plugin argument names. Throws InputError when a bare name is not found.
std::filesystem::path find_plugin(const std::string& given,
                                  const std::filesystem::path& base_directory = {});

/// \brief Loads and registers a plugin; loading the same file twice is a no-op. Throws
/// InputError naming the file for every way a plugin can be unusable.
const LoadedPlugin& load_plugin(const std::string& given,
                                const std::filesystem::path& base_directory = {});

/// \brief A "plugins" entry of a suite file. Loading a library runs its code, so an entry is
/// loaded only when `allowed` (--allow-suite-plugins), when it is a bare name found in
/// CTRLBENCH_PLUGIN_PATH (the user chose those directories), or when its file is loaded already
/// (--plugin); otherwise InputError. With `load` false (--dry-run) nothing is loaded: the file
/// is only checked, and the entry is added to suite_plugins_not_loaded(). Returns whether the
/// plugin's controllers are registered.
bool load_suite_plugin(const std::string& given, const std::filesystem::path& base_directory,
                       bool allowed, bool load);

/// Plugins loaded so far, in load order.
const std::vector<LoadedPlugin>& loaded_plugins();

/// Suite "plugins" entries load_suite_plugin did not load (load false), as given.
const std::vector<std::string>& suite_plugins_not_loaded();

}  // namespace ctrlbench
