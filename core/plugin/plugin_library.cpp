#include "core/plugin/plugin_library.hpp"

#include <dlfcn.h>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/text_file.hpp"

namespace ctrlbench {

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
                     fmt::format("the plugin was built with [{}], this ctrlbench with [{}]: "
                                 "rebuild the plugin with the same compiler, standard library, "
                                 "Eigen and flags",
                                 theirs, own));
  }
  // The PluginLibrary owns the handle from here on, and closes it.
  return std::shared_ptr<const PluginLibrary>(new PluginLibrary(file, guard.release(), descriptor));
}

PluginLibrary::~PluginLibrary() { dlclose(handle_); }

}  // namespace ctrlbench
