// A plugin whose descriptor does not match this ctrlbench: the ABI version (BROKEN_ABI) or the
// build fingerprint (BROKEN_FINGERPRINT) differs. Built without ctrlbench_add_controller_plugin,
// which would write a correct descriptor.
#include "core/plugin/plugin_abi.hpp"

namespace {

ctrlbench::Controller* create(const char*, char*, std::size_t) { return nullptr; }
void destroy(ctrlbench::Controller*) {}
const char* const kNames[] = {"broken"};
const char* const kSummaries[] = {"never loads"};

}  // namespace

extern "C" __attribute__((visibility("default"))) const CtrlbenchPluginDescriptor*
CTRLBENCH_PLUGIN_ENTRY_POINT() {
#if defined(BROKEN_ABI)
  static const CtrlbenchPluginDescriptor kDescriptor{
      CTRLBENCH_PLUGIN_ABI_VERSION + 1, "", 1, kNames, kSummaries, &create, &destroy, "", "", 1};
#else
  static const CtrlbenchPluginDescriptor kDescriptor{CTRLBENCH_PLUGIN_ABI_VERSION,
                                                     "gcc 1.0; libstdc++ 1; Eigen 2.0.0",
                                                     1,
                                                     kNames,
                                                     kSummaries,
                                                     &create,
                                                     &destroy,
                                                     "",
                                                     "",
                                                     1};
#endif
  return &kDescriptor;
}
