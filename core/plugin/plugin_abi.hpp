// The binary interface between ctrlbench and a controller plugin: one extern "C" entry point,
// CTRLBENCH_PLUGIN_ENTRY_POINT, returning a descriptor. Controllers cross it as C++ objects
// (ctrlbench::Controller), so plugin and host must agree on more than the C ABI: the compiler,
// the C++ standard library and Eigen's alignment all shape the objects' layout. The build
// fingerprint names them, and the loader refuses a plugin whose fingerprint differs from its own.
// Objects a plugin created are destroyed by the plugin (destroy), and the library stays loaded
// until the last of them is gone (core/plugin/loaded_controller.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace ctrlbench {
class Controller;
}

/// Bumped whenever CtrlbenchPluginDescriptor, the Controller interface or a type it is handed
/// (RigidBodyModel, ControllerInput, ...) changes, with the entry point's name, so that an older
/// plugin is refused by name before any of its objects is used.
/// 2: RigidBodyModel's direct methods return a SolverStatus and are declared by direct_methods();
///    the engine stepping moved to PhysicsEngine.
/// 3: the descriptor carries the plugin's build type, compile flags and whether it was optimised.
/// 4: RigidBodyModel has the direct method inverse_dynamics_with_reference_velocity (M a + C v + G
///    in one pass).
#define CTRLBENCH_PLUGIN_ABI_VERSION 4
#define CTRLBENCH_PLUGIN_ENTRY_POINT ctrlbench_plugin_v4
#define CTRLBENCH_PLUGIN_ENTRY_POINT_NAME "ctrlbench_plugin_v4"

extern "C" {

struct CtrlbenchPluginDescriptor {
  std::uint32_t abi_version;  ///< CTRLBENCH_PLUGIN_ABI_VERSION of the plugin's build
  const char* fingerprint;    ///< ctrlbench::build_fingerprint() of the plugin's build
  std::size_t controller_count;
  const char* const* names;      ///< controller_count names
  const char* const* summaries;  ///< controller_count one-line summaries
  /// A new, unconfigured controller, or nullptr with a message in `error` (error_size bytes,
  /// NUL-terminated) if the name is unknown or its factory threw.
  ctrlbench::Controller* (*create)(const char* name, char* error, std::size_t error_size);
  /// Destroys a controller this plugin created (its destructor lives in the plugin).
  void (*destroy)(ctrlbench::Controller* controller);
  /// How the plugin was compiled: not part of the fingerprint (a debug build loads and runs
  /// correctly), but reported, because it sets what an update costs.
  const char* build_type;   ///< CMake's configuration ("" when none was set)
  const char* build_flags;  ///< the C++ flags of that configuration
  std::uint32_t optimized;  ///< 1 if the compiler optimised the plugin (__OPTIMIZE__)
};

using CtrlbenchPluginEntry = const CtrlbenchPluginDescriptor* (*)();
}

namespace ctrlbench {

/// The compiler, C++ standard library, Eigen version and Eigen alignment of the translation unit
/// that calls it: host and plugin must match.
inline std::string build_fingerprint() {
  std::string out;
#if defined(__clang__)
  out += "clang " __clang_version__;
#elif defined(__GNUC__)
  out += "gcc " __VERSION__;
#else
  out += "unknown compiler";
#endif
#if defined(_GLIBCXX_RELEASE)
  out +=
      "; libstdc++ " + std::to_string(_GLIBCXX_RELEASE) + " (" + std::to_string(__GLIBCXX__) + ")";
#elif defined(_LIBCPP_VERSION)
  out += "; libc++ " + std::to_string(_LIBCPP_VERSION);
#endif
  out += "; C++ " + std::to_string(__cplusplus);
  out += "; Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
  out += "; EIGEN_MAX_ALIGN_BYTES " + std::to_string(EIGEN_MAX_ALIGN_BYTES);
  out += "; EIGEN_MAX_STATIC_ALIGN_BYTES " + std::to_string(EIGEN_MAX_STATIC_ALIGN_BYTES);
  return out;
}

}  // namespace ctrlbench
