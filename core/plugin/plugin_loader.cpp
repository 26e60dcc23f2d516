#include "core/plugin/plugin_loader.hpp"

#include <array>
#include <cstdlib>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/plugin/loaded_controller.hpp"
#include "core/plugin/plugin_library.hpp"

namespace ctrlbench {
namespace {

std::vector<LoadedPlugin>& plugins() {
  static std::vector<LoadedPlugin> loaded;
  return loaded;
}

std::vector<std::string>& not_loaded() {
  static std::vector<std::string> entries;
  return entries;
}

/// A plugin given as a bare name, looked up in CTRLBENCH_PLUGIN_PATH.
bool is_bare_name(const std::string& given) {
  return given.find('/') == std::string::npos && std::filesystem::path(given).extension() != ".so";
}

const LoadedPlugin* find_loaded(const std::filesystem::path& canonical) {
  for (const auto& loaded : plugins()) {
    if (loaded.file == canonical) return &loaded;
  }
  return nullptr;
}

std::vector<std::filesystem::path> search_path() {
  std::vector<std::filesystem::path> out;
  const char* value = std::getenv("CTRLBENCH_PLUGIN_PATH");
  if (value == nullptr) return out;
  std::stringstream in(value);
  for (std::string dir; std::getline(in, dir, ':');) {
    if (!dir.empty()) out.emplace_back(dir);
  }
  return out;
}

/// Creates a controller through the plugin; the wrapper keeps the library loaded.
std::unique_ptr<Controller> create(const std::shared_ptr<const PluginLibrary>& library,
                                   const std::string& name) {
  std::array<char, 512> error{};
  Controller* raw = library->descriptor().create(name.c_str(), error.data(), error.size());
  if (raw == nullptr) {
    throw InputError(library->file().string(), "",
                     fmt::format("cannot create controller '{}': {}", name, error.data()));
  }
  return std::make_unique<LoadedController>(library, raw);
}

}  // namespace

std::filesystem::path find_plugin(const std::string& given,
                                  const std::filesystem::path& base_directory) {
  const std::filesystem::path path(given);
  if (!is_bare_name(given)) {
    return path.is_relative() && !base_directory.empty() ? base_directory / path : path;
  }
  const auto dirs = search_path();
  for (const auto& dir : dirs) {
    for (const auto& candidate :
         {given, fmt::format("lib{}.so", given), fmt::format("{}.so", given)}) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(dir / candidate, ec)) return dir / candidate;
    }
  }
  std::string where;
  for (const auto& dir : dirs)
    where = where.empty() ? dir.string() : fmt::format("{}:{}", where, dir.string());
  throw InputError(given, "",
                   fmt::format("no plugin of that name in CTRLBENCH_PLUGIN_PATH ({}); give a "
                               "path to the .so file, or add its directory to "
                               "CTRLBENCH_PLUGIN_PATH",
                               where.empty() ? "not set" : where));
}

const LoadedPlugin& load_plugin(const std::string& given,
                                const std::filesystem::path& base_directory) {
  const std::filesystem::path file = find_plugin(given, base_directory);
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  if (const LoadedPlugin* loaded = find_loaded(canonical)) return *loaded;
  const auto library = PluginLibrary::open(canonical);
  const CtrlbenchPluginDescriptor& d = library->descriptor();
  auto& registry = ControllerRegistry::instance();
  LoadedPlugin plugin{canonical,
                      sha256_hex(read_text_file(canonical, FileKind::kPlugin)),
                      {},
                      d.build_type != nullptr ? d.build_type : "",
                      d.build_flags != nullptr ? d.build_flags : "",
                      d.optimized != 0};
  if (d.controller_count == 0) {
    throw InputError(canonical.string(), "", "the plugin provides no controller");
  }
  // Check everything before registering anything: a refused plugin leaves no trace.
  for (std::size_t i = 0; i < d.controller_count; ++i) {
    const std::string name = d.names[i];
    if (const auto* existing = registry.find(name)) {
      throw InputError(
          canonical.string(), "",
          fmt::format(
              "controller '{}' clashes with the {} one{}", name,
              existing->origin == "built-in" ? "built-in" : "loaded",
              existing->origin == "built-in" ? "" : fmt::format(" from {}", existing->origin)));
    }
    create(library, name);  // a factory that fails, fails now
    plugin.controllers.push_back(name);
  }
  for (std::size_t i = 0; i < d.controller_count; ++i) {
    const std::string name = d.names[i];
    registry.add({name, d.summaries[i], canonical.string(),
                  [library, name]() { return create(library, name); }});
  }
  plugins().push_back(std::move(plugin));
  return plugins().back();
}

bool load_suite_plugin(const std::string& given, const std::filesystem::path& base_directory,
                       bool allowed, bool load) {
  const std::filesystem::path file = find_plugin(given, base_directory);
  require_plugin_file(file);
  std::error_code ec;
  if (find_loaded(std::filesystem::weakly_canonical(file, ec)) != nullptr) return true;
  if (!allowed && !is_bare_name(given)) {
    throw InputError("", "",
                     fmt::format("loading a plugin named by a suite file runs its code ('{}'); "
                                 "allowed: pass --allow-suite-plugins, or load it with --plugin "
                                 "or CTRLBENCH_PLUGIN_PATH",
                                 given));
  }
  if (!load) {
    not_loaded().push_back(given);
    return false;
  }
  load_plugin(given, base_directory);
  return true;
}

const std::vector<LoadedPlugin>& loaded_plugins() { return plugins(); }

const std::vector<std::string>& suite_plugins_not_loaded() { return not_loaded(); }

}  // namespace ctrlbench
