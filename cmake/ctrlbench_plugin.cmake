# ctrlbench_add_controller_plugin(<name> <source>...)
#
# Builds <name>.so, a ctrlbench controller plugin: a MODULE library with the controllers its
# sources register with CTRLBENCH_REGISTER_CONTROLLER, the plugin entry point, and the core
# library linked in statically. Symbols are hidden, except the entry point, and every symbol must
# resolve at link time, so a plugin that would fail to load fails to build instead. Load it with
# `ctrlbench run SUITE --plugin path/to/<name>.so`, a "plugins" list in the suite, or
# CTRLBENCH_PLUGIN_PATH.
function(ctrlbench_add_controller_plugin name)
  if(NOT ARGN)
    message(FATAL_ERROR "ctrlbench_add_controller_plugin(${name}): no source files")
  endif()
  add_library(${name} MODULE ${ARGN} ${CTRLBENCH_PLUGIN_ENTRY_SOURCE})
  target_link_libraries(${name} PRIVATE ctrlbench::core)
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_definitions(${name} PRIVATE CTRLBENCH_PLUGIN=1)
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  # GCC marks a library with "unique" symbols (statics of inline functions) as never to be
  # unloaded; without them the library really unloads with its last controller.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  # Configured without a build type, a single-configuration generator compiles at -O0, where an
  # update costs some 20 times what it costs optimised and Eigen checks every index: such a plugin
  # is built as CMake's RelWithDebInfo builds (-O2, NDEBUG), without the debug information. A
  # build type the author sets is kept.
  target_compile_options(${name} PRIVATE $<$<CONFIG:>:-O2>)
  target_compile_definitions(${name} PRIVATE $<$<CONFIG:>:NDEBUG>)
  # The build type and flags travel in the plugin's descriptor (core/plugin/plugin_abi.hpp) to the
  # report's provenance, and check-plugin and timing flag an unoptimised plugin.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
  if(CMAKE_BUILD_TYPE)
    set(build_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
  else()
    set(build_flags "${CMAKE_CXX_FLAGS} -O2 -DNDEBUG")
  endif()
  string(STRIP "${build_flags}" build_flags)
  string(REPLACE "\"" "" build_flags "${build_flags}")
  target_compile_definitions(${name} PRIVATE
    "CTRLBENCH_PLUGIN_BUILD_TYPE=\"$<CONFIG>\"" "CTRLBENCH_PLUGIN_BUILD_FLAGS=\"${build_flags}\"")
  target_link_options(${name} PRIVATE "LINKER:--exclude-libs,ALL")
  # clang leaves the sanitizers' runtime to the executable, so a sanitized clang plugin cannot
  # resolve every symbol when it is linked.
  if(NOT (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND CTRLBENCH_SANITIZE))
    target_link_options(${name} PRIVATE "LINKER:--no-undefined")
  endif()
endfunction()
