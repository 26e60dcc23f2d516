#include "core/plugin/plugin_library.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"

namespace ctrlbench {
namespace {

/// The fields of a build_fingerprint(), each under its name: the first is the compiler, the
/// others are named by their first word ("Eigen", "EIGEN_MAX_ALIGN_BYTES", ...).
std::vector<std::pair<std::string, std::string>> fingerprint_fields(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> fields;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find("; ", start), text.size());
    const std::string field = text.substr(start, end - start);
    fields.emplace_back(fields.empty() ? "compiler" : field.substr(0, field.find(' ')), field);
    start = end + 2;
  }
  return fields;
}

}  // namespace

std::string fingerprint_differences(const std::string& plugin, const std::string& host) {
  const auto theirs = fingerprint_fields(plugin), ours = fingerprint_fields(host);
  const auto value_in = [](const auto& fields, const std::string& name) {
    for (const auto& [key, value] : fields) {
      if (key == name) return value;
    }
    return std::string("nothing");
  };
  std::vector<std::string> differences;
  for (const auto& [name, value] : ours) {
    const std::string other = value_in(theirs, name);
    if (other != value) differences.push_back(fmt::format("'{}' against '{}'", other, value));
  }
  for (const auto& [name, value] : theirs) {
    if (value_in(ours, name) == "nothing") {
      differences.push_back(fmt::format("'{}' against nothing", value));
    }
  }
  return fmt::format("{}: {}", differences.size() == 1 ? "field" : "fields",
                     fmt::join(differences, ", "));
}

void require_plugin_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    throw InputError(file.string(), "", "no such plugin file");
  }
  require_regular_file(file, FileKind::kPlugin);
}

std::shared_ptr<const PluginLibrary> PluginLibrary::open(const std::filesystem::path& file) {
  require_plugin_file(file);
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InputError(file.string(), "",
                     fmt::format("cannot load the plugin (not a shared library, or a symbol it "
                                 "needs is missing): {}",
                                 why != nullptr ? why : "dlopen failed"));
  }
  // From here on the handle is closed on every error path.
  std::unique_ptr<void, int (*)(void*)> guard(handle, dlclose);
  void* symbol = dlsym(handle, CTRLBENCH_PLUGIN_ENTRY_POINT_NAME);
  if (symbol == nullptr) {
    throw InputError(file.string(), "",
                     fmt::format("no entry point {}: not a ctrlbench controller plugin (build it "
                                 "with ctrlbench_add_controller_plugin)",
                                 CTRLBENCH_PLUGIN_ENTRY_POINT_NAME));
  }
  const auto entry = reinterpret_cast<CtrlbenchPluginEntry>(symbol);
  const CtrlbenchPluginDescriptor* descriptor = entry();
  if (descriptor == nullptr) {
    throw InputError(file.string(), "", "the plugin's entry point returned no descriptor");
  }
  if (descriptor->abi_version != CTRLBENCH_PLUGIN_ABI_VERSION) {
    throw InputError(file.string(), "",
                     fmt::format("plugin ABI version {}, this ctrlbench has {}: rebuild the "
                                 "plugin against this ctrlbench",
                                 descriptor->abi_version, CTRLBENCH_PLUGIN_ABI_VERSION));
  }
  const std::string own = build_fingerprint();
  const std::string theirs = descriptor->fingerprint != nullptr ? descriptor->fingerprint : "";
  if (theirs != own) {
    throw InputError(file.string(), "",
                     fmt::format("the plugin's build differs from this ctrlbench's in {} (the "
                                 "plugin's first); the plugin was built with [{}], this "
                                 "ctrlbench with [{}]: rebuild the plugin with the same "
                                 "compiler, standard library, Eigen and flags",
                                 fingerprint_differences(theirs, own), theirs, own));
  }
  // The PluginLibrary owns the handle from here on, and closes it.
  return std::shared_ptr<const PluginLibrary>(new PluginLibrary(file, guard.release(), descriptor));
}

PluginLibrary::~PluginLibrary() { dlclose(handle_); }

}  // namespace ctrlbench
