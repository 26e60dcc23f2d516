cmake_minimum_required(VERSION 3.25)
project(ctrlbench VERSION 0.2.0 LANGUAGES CXX)

# Release unless told otherwise: every timing and every README command assumes an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CTRLBENCH_WERROR "Treat warnings as errors" OFF)
option(CTRLBENCH_NATIVE "Optimise for this CPU (-march=native); breaks valgrind on AVX-512 hosts" OFF)
option(CTRLBENCH_BUILD_TESTS "Build the Catch2 tests" ON)
option(CTRLBENCH_BUILD_BENCHMARKS "Build the Google Benchmark timings" ON)
option(CTRLBENCH_WITH_LIBMVEC "exp/log/tanh/sin/cos over arrays from glibc's libmvec where it links" ON)
set(CTRLBENCH_WITH_MUJOCO AUTO CACHE STRING
    "MuJoCo plant backend: AUTO (if libmujoco-dev is found), ON (required) or OFF")
set_property(CACHE CTRLBENCH_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)
set(CTRLBENCH_WITH_MPI AUTO CACHE STRING
    "MPI runs of a suite (ctrlbench run --mpi): AUTO (if libopenmpi-dev is found), ON or OFF")
set_property(CACHE CTRLBENCH_WITH_MPI PROPERTY STRINGS AUTO ON OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(orocos_kdl REQUIRED)  # variables only, no imported target
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)  # librsvg and cairo: the figures' PDF and PNG
# NLopt: the tuner's optimizers (tuning/). Debian's libnlopt-cxx-dev has the C++ header
# nlopt.hpp and the library built with it; libnlopt-dev the same C API without the C++ parts.
find_package(NLopt REQUIRED CONFIG PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
if(TARGET NLopt::nlopt_cxx)
  set(ctrlbench_nlopt_target NLopt::nlopt_cxx)
else()
  set(ctrlbench_nlopt_target NLopt::nlopt)
endif()

# MuJoCo 2.2.2's CMake config on Debian points at a missing qhull include directory, so it is
# found by its header and library instead, as an imported target.
set(CTRLBENCH_HAS_MUJOCO OFF)
if(NOT CTRLBENCH_WITH_MUJOCO STREQUAL "OFF")
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY mujoco)
  if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    add_library(ctrlbench_mujoco UNKNOWN IMPORTED)
    set_target_properties(ctrlbench_mujoco PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIBRARY}
                                                      INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})
    set(CTRLBENCH_HAS_MUJOCO ON)
    message(STATUS "MuJoCo plant backend: ${MUJOCO_LIBRARY}")
  elseif(CTRLBENCH_WITH_MUJOCO STREQUAL "ON")
    message(FATAL_ERROR "CTRLBENCH_WITH_MUJOCO=ON but libmujoco-dev was not found")
  else()
    message(STATUS "MuJoCo plant backend: off (libmujoco-dev not found)")
  endif()
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer over everything built here (.ci/run runs the
# unit tests so). The allocation counter then counts through ASan's allocator hook.
option(CTRLBENCH_SANITIZE "build with -fsanitize=address,undefined" OFF)
# libFuzzer (clang only): everything instrumented for coverage and sanitized; builds the target
# tests/fuzz/suite_fuzzer.cpp.
option(CTRLBENCH_FUZZ "build the libFuzzer target of suite parsing (needs clang)" OFF)
if(CTRLBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CTRLBENCH_FUZZ needs clang: CC=clang-14 CXX=clang++-14 cmake ...")
  endif()
  set(CTRLBENCH_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CTRLBENCH_SANITIZE)
  # GCC's -Wmaybe-uninitialized gives false positives under the sanitizers' instrumentation
  # (std::regex's std::function members, here); the Release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(ctrlbench_warnings INTERFACE)
target_compile_options(ctrlbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    $<$<BOOL:${CTRLBENCH_WERROR}>:-Werror>)

# Build information, regenerated at every build so the report names the real commit.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(CTRLBENCH_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
string(STRIP "${CTRLBENCH_BUILD_FLAGS}" CTRLBENCH_BUILD_FLAGS)
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(ctrlbench_build_info
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cpp.in
    -DOUTPUT=${build_info_cpp}
    -DPROJECT_VERSION=${PROJECT_VERSION}
    -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID}
    -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCTRLBENCH_BUILD_FLAGS=${CTRLBENCH_BUILD_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "Recording build information")

# The web page's assets (the vendored uPlot, the page's script and style sheet), compiled in as
# byte arrays, so `ctrlbench html` writes one self-contained page from the executable alone.
set(web_asset_list
  uplot_script=${CMAKE_CURRENT_SOURCE_DIR}/reports/web/vendor/uplot/uPlot.iife.min.js
  uplot_style=${CMAKE_CURRENT_SOURCE_DIR}/reports/web/vendor/uplot/uPlot.min.css
  page_script=${CMAKE_CURRENT_SOURCE_DIR}/reports/web/page.js
  page_style=${CMAKE_CURRENT_SOURCE_DIR}/reports/web/page.css)
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp)
set(web_asset_files "")
foreach(pair IN LISTS web_asset_list)
  string(REGEX REPLACE "^[^=]*=" "" asset_file "${pair}")
  list(APPEND web_asset_files "${asset_file}")
endforeach()
string(REPLACE ";" "\\;" web_asset_argument "${web_asset_list}")
add_custom_command(OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${web_asset_argument}" -DOUTPUT=${web_assets_cpp}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web_assets.cmake
  DEPENDS ${web_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web_assets.cmake
  COMMENT "Embedding the web page's assets")
set_source_files_properties(${web_assets_cpp} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# A fresh build (README's commands, CI) compiles the sources of each target in batches of 40, one
# unity file per batch: the nlohmann-json, fmt and Eigen templates the files share are then
# parsed and instantiated once per batch instead of once per file, which takes a fresh build of
# ctrlbench from about 14 to about 7 minutes of CPU. While editing, turn it off
# (-DCTRLBENCH_UNITY_BUILD=OFF) so that a change recompiles one file; the precompiled headers
# below then take over.
option(CTRLBENCH_UNITY_BUILD "compile each target's sources in unity batches" ON)
set(CMAKE_UNITY_BUILD ${CTRLBENCH_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 40)

set(CTRLBENCH_HAS_MPI OFF)
if(NOT CTRLBENCH_WITH_MPI STREQUAL "OFF")
  enable_language(C)  # FindMPI's C component needs it; only the C API is used
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    set(CTRLBENCH_HAS_MPI ON)
  elseif(CTRLBENCH_WITH_MPI STREQUAL "ON")
    message(FATAL_ERROR "CTRLBENCH_WITH_MPI=ON but MPI (libopenmpi-dev) was not found")
  endif()
endif()
message(STATUS "MPI suite runs: ${CTRLBENCH_HAS_MPI}")
# glibc's vector math library (x86-64): the control laws evaluate their exp, log and tanh two
# entries per call with it (core/math/vector_math.hpp); without it, one std:: call per entry.
set(CTRLBENCH_HAS_LIBMVEC OFF)
if(CTRLBENCH_WITH_LIBMVEC)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LIBRARIES mvec)
  check_cxx_source_compiles([[
    #include <emmintrin.h>
    extern "C" __m128d _ZGVbN2v_exp(__m128d);
    int main() { return static_cast<int>(_mm_cvtsd_f64(_ZGVbN2v_exp(_mm_set1_pd(0.0)))); }
  ]] CTRLBENCH_LIBMVEC_LINKS)
  unset(CMAKE_REQUIRED_LIBRARIES)
  if(CTRLBENCH_LIBMVEC_LINKS)
    set(CTRLBENCH_HAS_LIBMVEC ON)
  endif()
endif()
message(STATUS "libmvec two-lane math: ${CTRLBENCH_HAS_LIBMVEC}")

# Definitions every layer above the plugin SDK is compiled with, and whatever includes their
# headers (the SDK is compiled for plugins, which know none of these).
add_library(ctrlbench_features INTERFACE)
target_compile_definitions(ctrlbench_features
  INTERFACE CTRLBENCH_HAS_MUJOCO=$<IF:$<BOOL:${CTRLBENCH_HAS_MUJOCO}>,1,0>
            CTRLBENCH_SANITIZE=$<IF:$<BOOL:${CTRLBENCH_SANITIZE}>,1,0>
            CTRLBENCH_HAS_MPI=$<IF:$<BOOL:${CTRLBENCH_HAS_MPI}>,1,0>
            CTRLBENCH_HAS_LIBMVEC=$<IF:$<BOOL:${CTRLBENCH_HAS_LIBMVEC}>,1,0>)
set_target_properties(ctrlbench_features PROPERTIES EXPORT_NAME features)

# The command-line application: its commands (app/), over the library. The tests call the
# commands in process, so they link it too. Declared before the library: Ninja starts the
# compilations that are ready in the order of declaration, and the application's batches, which
# only the final link waits for, then share the two cores with the library's from the start.
file(GLOB ctrlbench_app_sources CONFIGURE_DEPENDS app/*.cpp)
list(FILTER ctrlbench_app_sources EXCLUDE REGEX "app/main\\.cpp$")
add_library(ctrlbench_app STATIC ${ctrlbench_app_sources})
target_link_libraries(ctrlbench_app PUBLIC ctrlbench::library ctrlbench_figure_files
                                     PRIVATE CLI11::CLI11 ctrlbench_warnings)
# The commands parse arguments and hand the work to the library: -O2 is plenty, and it compiles
# the header-only CLI11 (half of the application's code) a third faster than -O3.
target_compile_options(ctrlbench_app PRIVATE $<$<CONFIG:Release>:-O2>)
# Each command file registers its options with CLI11, whose inline code every batch compiles
# again: two batches, one per core, are the fastest (24 s against 30 s for five).
set_target_properties(ctrlbench_app PROPERTIES UNITY_BUILD_BATCH_SIZE 11)
# The library in layers, bottom up (docs/architecture.md). The first four are the plugin SDK:
# what a controller needs to be written outside the tree, the Controller interface and the
# parameter declarations with their validation. Plugins link them statically (ctrlbench::core);
# ctrlbench links them too, so both run the same code.
include(cmake/ctrlbench_layers.cmake)
# base: errors, types, the registry, text helpers, and the header-only maths and allocation
# counter interface (the counter's implementation is chosen at the final link).
ctrlbench_layer(base SDK
  PATHS core/error.hpp core/error.cpp core/types.hpp core/registry.hpp core/support/ core/math/
        core/diagnostics/
  EXCLUDE "core/diagnostics/" "core/math/math_kernels\\.cpp$")
target_include_directories(ctrlbench_base PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:include/ctrlbench>)
target_link_libraries(ctrlbench_base PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
target_compile_features(ctrlbench_base PUBLIC cxx_std_20)
target_compile_options(ctrlbench_base PUBLIC $<BUILD_INTERFACE:$<$<BOOL:${CTRLBENCH_NATIVE}>:-march=native>>)
# json: checked reading of JSON documents, with the line of every value and declared shapes.
ctrlbench_layer(json SDK PATHS core/json/ DEPENDS base)
# params: parameter declarations (ranges, name tables, schemas, bindings) and their JSON Schema.
ctrlbench_layer(params SDK PATHS core/params/ DEPENDS json)
# core: the Controller interface and what it sees (the nominal model's interface).
ctrlbench_layer(core SDK
  PATHS core/control/ core/model/rigid_body_model.hpp core/plugin/plugin_abi.hpp
        core/plugin/plugin_entry.cpp controllers/nominal_dynamics.hpp controllers/nominal_dynamics.cpp
  DEPENDS params
  EXCLUDE "core/plugin/plugin_entry\\.cpp$")
add_library(ctrlbench::core ALIAS ctrlbench_core)
set_target_properties(ctrlbench_core PROPERTIES OUTPUT_NAME ctrlbench_core)
# The headers a plugin includes, and only those: the SDK's layers and its interface files.
set(ctrlbench_plugin_headers
  core/types.hpp core/error.hpp core/registry.hpp core/math/sig.hpp
  core/control/controller.hpp core/control/controller_base.hpp core/control/settling_bound.hpp
  core/model/rigid_body_model.hpp core/plugin/plugin_abi.hpp controllers/nominal_dynamics.hpp)
file(GLOB ctrlbench_sdk_layer_headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  core/support/*.hpp core/json/*.hpp core/params/*.hpp)
list(APPEND ctrlbench_plugin_headers ${ctrlbench_sdk_layer_headers})

# kernels: the process's exp, log, tanh, sin and cos over arrays (libmvec's wide or portable
# variants, chosen at run time), and the array powers built on them.
ctrlbench_layer(kernels
  PATHS core/math/math_kernels.hpp core/math/math_kernels.cpp core/math/vector_math.hpp
        core/math/sig_powers.hpp
  DEPENDS base)
target_link_libraries(ctrlbench_kernels PUBLIC $<$<BOOL:${CTRLBENCH_HAS_LIBMVEC}>:mvec>)
# files: durable writes, the output-folder lock, digests.
ctrlbench_layer(files PATHS core/files/ DEPENDS base)
target_link_libraries(ctrlbench_files PRIVATE OpenSSL::Crypto)
# The simulated world: plants, references and disturbances, the closed loop and its metrics.
ctrlbench_layer(model PATHS core/model/ DEPENDS core kernels)
ctrlbench_layer(scenario PATHS core/scenario/ DEPENDS core)
ctrlbench_layer(plugin PATHS core/plugin/ DEPENDS core files)
ctrlbench_layer(sim PATHS core/sim/ DEPENDS model scenario)
ctrlbench_layer(metrics PATHS core/metrics/ DEPENDS sim)
ctrlbench_layer(statistics PATHS core/statistics/ DEPENDS metrics)
ctrlbench_layer(sweep PATHS core/sweep/ DEPENDS metrics)
# suite: the suite format, read into run specs.
ctrlbench_layer(suite PATHS core/suite/ DEPENDS sweep plugin)
# batch: a batch's items on local threads or MPI ranks, its shards, its journal and its folder.
if(CTRLBENCH_HAS_MPI)
  set(ctrlbench_mpi_excluded "core/batch/mpi_unavailable\\.cpp$")
else()
  set(ctrlbench_mpi_excluded "core/batch/mpi_ranks\\.cpp$")
endif()
ctrlbench_layer(batch PATHS core/batch/ DEPENDS json files EXCLUDE ${ctrlbench_mpi_excluded})
target_link_libraries(ctrlbench_batch PUBLIC Threads::Threads
                                      PRIVATE $<$<BOOL:${CTRLBENCH_HAS_MPI}>:MPI::MPI_C>)
# execute: a run spec executed into a result; many of them on threads.
ctrlbench_layer(execute PATHS core/execute/ DEPENDS suite batch)
# report: the report format, its writer and the results journal.
ctrlbench_layer(report PATHS core/report/ DEPENDS execute SOURCES ${build_info_cpp})
add_dependencies(ctrlbench_report ctrlbench_build_info)
ctrlbench_layer(timing PATHS core/timing/ DEPENDS execute)
# run: the library API (core/run/run_api.hpp), which the commands, the tuner and Python share.
# analysis: what a report's runs say together: sweep aggregates and paired statistics.
ctrlbench_layer(analysis PATHS core/analysis/ DEPENDS report statistics)
ctrlbench_layer(run PATHS core/run/ DEPENDS analysis timing)
# library: the built-in controllers, plants and scenarios (self-registering), the renderers and
# the tuner. Consumers link it whole-archive (ctrlbench::library) or the linker drops the
# components.
if(CTRLBENCH_HAS_MUJOCO)
  set(ctrlbench_mujoco_excluded "plants/mujoco_unavailable\\.cpp$")
else()
  set(ctrlbench_mujoco_excluded "plants/mujoco/")
endif()
ctrlbench_layer(library RECURSIVE
  PATHS controllers/ plants/ scenarios/ reports/ tuning/ falsification/
  DEPENDS run
  SOURCES ${web_assets_cpp}
  EXCLUDE "controllers/nominal_dynamics\\.cpp$" "reports/figures/figure_files\\.cpp$"
          ${ctrlbench_mujoco_excluded})
# figure_files: a figure's PDF and PNG, rendered from its SVG by librsvg onto cairo surfaces.
# The command line links it; the library and the Python module stay free of librsvg, cairo and
# the GLib stack they bring.
ctrlbench_layer(figure_files
  PATHS reports/figures/figure_files.hpp reports/figures/figure_files.cpp
  DEPENDS files)
pkg_check_modules(ctrlbench_rsvg REQUIRED IMPORTED_TARGET librsvg-2.0>=2.52 cairo-pdf cairo-png)
target_link_libraries(ctrlbench_figure_files PRIVATE PkgConfig::ctrlbench_rsvg)
ctrlbench_layer_check()
target_include_directories(ctrlbench_library SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ctrlbench_library
  PUBLIC Boost::headers ${orocos_kdl_LIBRARIES}
  PRIVATE OpenSSL::Crypto urdfdom::urdfdom_model ${ctrlbench_nlopt_target}
          $<$<BOOL:${CTRLBENCH_HAS_MUJOCO}>:ctrlbench_mujoco>)
target_compile_definitions(ctrlbench_library PRIVATE CTRLBENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The third-party headers nearly every source includes, parsed once per target instead of once
# per file: the largest share of a fresh build's time.
# A unity batch parses them once anyway, so they are precompiled only in a file-by-file build.
if(CTRLBENCH_UNITY_BUILD)
  set(ctrlbench_precompiled_headers_default OFF)
else()
  set(ctrlbench_precompiled_headers_default ON)
endif()
option(CTRLBENCH_PRECOMPILED_HEADERS "precompile Eigen, nlohmann-json and fmt"
       ${ctrlbench_precompiled_headers_default})
if(CTRLBENCH_PRECOMPILED_HEADERS)
  set(ctrlbench_heavy_headers <Eigen/Core> <Eigen/Dense> <nlohmann/json.hpp> <fmt/format.h>)
  target_precompile_headers(ctrlbench_library PRIVATE ${ctrlbench_heavy_headers})
endif()

set_target_properties(ctrlbench_library PROPERTIES EXPORT_NAME library_archive
                                                   OUTPUT_NAME ctrlbench)
add_library(ctrlbench_allocation_counter STATIC core/diagnostics/allocation_counter.cpp)
target_include_directories(ctrlbench_allocation_counter
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                  $<INSTALL_INTERFACE:include/ctrlbench>)
target_link_libraries(ctrlbench_allocation_counter PRIVATE $<BUILD_INTERFACE:ctrlbench_warnings>)
target_compile_definitions(ctrlbench_allocation_counter
  PRIVATE CTRLBENCH_SANITIZE=$<IF:$<BOOL:${CTRLBENCH_SANITIZE}>,1,0>)
set_target_properties(ctrlbench_allocation_counter PROPERTIES POSITION_INDEPENDENT_CODE ON
                      EXPORT_NAME allocation_counter OUTPUT_NAME ctrlbench_allocation_counter)
add_library(ctrlbench::allocation_counter ALIAS ctrlbench_allocation_counter)

# The library API (core/run/run_api.hpp) for programs that embed ctrlbench: the library linked
# whole, so the self-registering built-in components come with it.
# The archive is named by its exported name: an installed package knows no other, and CMake
# does not rename targets inside $<LINK_LIBRARY:...> when it exports them.
add_library(ctrlbench::library_archive ALIAS ctrlbench_library)
add_library(ctrlbench_whole INTERFACE)
target_link_libraries(ctrlbench_whole
                      INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ctrlbench::library_archive>"
                                "$<LINK_LIBRARY:WHOLE_ARCHIVE,ctrlbench::allocation_counter>")
set_target_properties(ctrlbench_whole PROPERTIES EXPORT_NAME library)
add_library(ctrlbench::library ALIAS ctrlbench_whole)

if(CTRLBENCH_PRECOMPILED_HEADERS)
  target_precompile_headers(ctrlbench_app PRIVATE ${ctrlbench_heavy_headers})
endif()

add_executable(ctrlbench app/main.cpp)
target_link_libraries(ctrlbench PRIVATE ctrlbench_app ctrlbench_warnings)

# Controller plugins, in the tree (tests, examples) as outside it (the installed package).
set(CTRLBENCH_PLUGIN_ENTRY_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/core/plugin/plugin_entry.cpp)
include(cmake/ctrlbench_plugin.cmake)

# cmake --install: the ctrlbench command, the plugin SDK (ctrlbench::core: the plugin headers and
# their library), the library API (ctrlbench::library: every header of core/ and the library)
# and a CMake package (find_package(ctrlbench), then ctrlbench_add_controller_plugin() or
# target_link_libraries(... ctrlbench::library)).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ctrlbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The plugin author's material: the example plugin project and the guide.
install(DIRECTORY examples/super_twisting DESTINATION ${CMAKE_INSTALL_DATADIR}/ctrlbench/examples)
install(FILES docs/plugins.md docs/timing.md DESTINATION ${CMAKE_INSTALL_DATADIR}/ctrlbench/docs)
get_property(ctrlbench_layer_targets GLOBAL PROPERTY CTRLBENCH_LAYER_TARGETS)
# The figure files are the command's, not the library API's.
list(REMOVE_ITEM ctrlbench_layer_targets ctrlbench_figure_files)
install(TARGETS ${ctrlbench_layer_targets} ctrlbench_features ctrlbench_allocation_counter
                ctrlbench_whole
        EXPORT ctrlbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(header IN LISTS ctrlbench_plugin_headers)
  get_filename_component(header_dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench/${header_dir})
endforeach()
# The library API's headers include only headers of core/: the test api.embed_example_installed
# builds examples/embed against the installed ones.
install(DIRECTORY core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench/core
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY tuning/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench/tuning
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY falsification/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ctrlbench/falsification
        FILES_MATCHING PATTERN "*.hpp")
set(ctrlbench_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ctrlbench)
install(EXPORT ctrlbenchTargets NAMESPACE ctrlbench:: DESTINATION ${ctrlbench_cmake_dir})
configure_package_config_file(cmake/ctrlbenchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ctrlbenchConfig.cmake INSTALL_DESTINATION ${ctrlbench_cmake_dir})
# 0.x: a minor version may change the plugin interface, so only the same minor version matches.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ctrlbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ctrlbenchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ctrlbenchConfigVersion.cmake
              cmake/ctrlbench_plugin.cmake core/plugin/plugin_entry.cpp
        DESTINATION ${ctrlbench_cmake_dir})

# The Python module (python/): built when pybind11 and the Python headers are found
# (pybind11-dev, python3-dev; .ci/bootstrap installs them), for Debian's interpreter
# /usr/bin/python3 unless Python3_EXECUTABLE names another.
set(CTRLBENCH_WITH_PYTHON AUTO CACHE STRING
    "Python module (import ctrlbench): AUTO (if pybind11 is found), ON (required) or OFF")
set_property(CACHE CTRLBENCH_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(CTRLBENCH_HAS_PYTHON OFF)
if(NOT CTRLBENCH_WITH_PYTHON STREQUAL "OFF")
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(CTRLBENCH_HAS_PYTHON ON)
    add_subdirectory(python)
  elseif(CTRLBENCH_WITH_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "CTRLBENCH_WITH_PYTHON=ON but pybind11 (pybind11-dev) or the Python "
                        "headers (python3-dev) were not found")
  endif()
endif()
message(STATUS "Python module: ${CTRLBENCH_HAS_PYTHON}")

if(CTRLBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CTRLBENCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
