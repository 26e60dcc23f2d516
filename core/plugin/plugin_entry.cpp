// Compiled into every controller plugin by ctrlbench_add_controller_plugin(), never into
// ctrlbench itself. In a plugin, CTRLBENCH_REGISTER_CONTROLLER registers into the plugin's own
// registry (the plugin is built with hidden visibility and loaded RTLD_LOCAL, so that registry is
// private to it); this file publishes that registry through the plugin entry point.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/plugin/plugin_abi.hpp"

// ctrlbench_add_controller_plugin defines both; a plugin built another way reports "unknown".
#ifndef CTRLBENCH_PLUGIN_BUILD_TYPE
#define CTRLBENCH_PLUGIN_BUILD_TYPE "unknown"
#endif
#ifndef CTRLBENCH_PLUGIN_BUILD_FLAGS
#define CTRLBENCH_PLUGIN_BUILD_FLAGS "unknown"
#endif

namespace {

// Read from the compiler itself, so it holds however the flags were passed.
#ifdef __OPTIMIZE__
constexpr std::uint32_t kOptimized = 1;
#else
constexpr std::uint32_t kOptimized = 0;
#endif

struct PluginTables {
  std::string fingerprint = ctrlbench::build_fingerprint();
  std::vector<std::string> names, summaries;
  std::vector<const char*> name_pointers, summary_pointers;
};

void write_error(char* error, std::size_t size, const std::string& message) {
  if (error != nullptr && size > 0) std::snprintf(error, size, "%s", message.c_str());
}

ctrlbench::Controller* create(const char* name, char* error, std::size_t error_size) {
  try {
    auto controller = ctrlbench::ControllerRegistry::instance().create(name);
    if (!controller) {
      write_error(error, error_size, std::string("no controller named '") + name + "'");
      return nullptr;
    }
    return controller.release();
  } catch (const std::exception& e) {
    write_error(error, error_size, std::string("the factory of '") + name + "' threw: " + e.what());
  } catch (...) {
    write_error(error, error_size, std::string("the factory of '") + name + "' threw");
  }
  return nullptr;
}

void destroy(ctrlbench::Controller* controller) { delete controller; }

const PluginTables& tables() {
  static const PluginTables kTables = [] {
    PluginTables t;
    const auto& registry = ctrlbench::ControllerRegistry::instance();
    t.names = registry.names();
    for (const auto& name : t.names) t.summaries.push_back(registry.find(name)->summary);
    for (std::size_t i = 0; i < t.names.size(); ++i) {
      t.name_pointers.push_back(t.names[i].c_str());
      t.summary_pointers.push_back(t.summaries[i].c_str());
    }
    return t;
  }();
  return kTables;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const CtrlbenchPluginDescriptor*
CTRLBENCH_PLUGIN_ENTRY_POINT() {
  static const CtrlbenchPluginDescriptor kDescriptor = [] {
    const PluginTables& t = tables();
    return CtrlbenchPluginDescriptor{CTRLBENCH_PLUGIN_ABI_VERSION,
                                     t.fingerprint.c_str(),
                                     t.names.size(),
                                     t.name_pointers.data(),
                                     t.summary_pointers.data(),
                                     &create,
                                     &destroy,
                                     CTRLBENCH_PLUGIN_BUILD_TYPE,
                                     CTRLBENCH_PLUGIN_BUILD_FLAGS,
                                     kOptimized};
  }();
  return &kDescriptor;
}
