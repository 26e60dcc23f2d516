# The plugin author's path, end to end:
#   1. install ctrlbench (the build in BUILD_DIR) into a temporary prefix;
#   2. configure and build examples/super_twisting against that prefix, as its README says;
#   3. run the installed `ctrlbench check-plugin` on the plugin;
#   4. run a suite that names the plugin and uses its controller next to built-in ones;
#   5. read the report: every run ok, the plugin recorded with its SHA-256.
include(${CMAKE_CURRENT_LIST_DIR}/../support/run_checked.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed bin/ctrlbench share/ctrlbench/examples/super_twisting/super_twisting.cpp
        share/ctrlbench/examples/super_twisting/CMakeLists.txt
        include/ctrlbench/core/control/controller.hpp
        include/ctrlbench/core/plugin/plugin_abi.hpp lib/libctrlbench_core.a
        lib/cmake/ctrlbench/ctrlbenchConfig.cmake lib/cmake/ctrlbench/ctrlbenchConfigVersion.cmake)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
# The plugin guide ships with the package.
if(NOT EXISTS ${prefix}/share/ctrlbench/docs/plugins.md)
  message(FATAL_ERROR "not installed: the plugin guide")
endif()
# The headers of core/ (the plugin SDK and the library API), nothing of the plants or the
# command line.
foreach(absent plants/two_link_arm.hpp app/app.hpp)
  if(EXISTS ${prefix}/include/ctrlbench/${absent})
    message(FATAL_ERROR "installed but not a plugin header: ${absent}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/super_twisting -B ${WORK_DIR}/example
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/example)
set(plugin ${WORK_DIR}/example/super_twisting.so)

# Configured as docs/plugins.md shows, without a build type, the plugin still compiles optimised.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/super_twisting -B ${WORK_DIR}/example-default
    -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/example-default --verbose)
if(NOT last_output MATCHES "super_twisting\\.cpp" OR NOT last_output MATCHES " -O2 " OR
   NOT last_output MATCHES "-DNDEBUG")
  message(FATAL_ERROR "a plugin without a build type did not compile with -O2 -DNDEBUG:\n"
          "${last_output}")
endif()

run(${prefix}/bin/ctrlbench check-plugin ${plugin})
if(NOT last_output MATCHES "all checks passed")
  message(FATAL_ERROR "check-plugin did not pass:\n${last_output}")
endif()

# A version the package cannot serve is refused at configure time.
file(WRITE ${WORK_DIR}/too_new/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.25)\nproject(too_new LANGUAGES CXX)\n"
     "find_package(ctrlbench 9.0 REQUIRED)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/too_new -B ${WORK_DIR}/too_new/build
                -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0 OR NOT "${out}${err}" MATCHES "compatible with requested version")
  message(FATAL_ERROR "an incompatible ctrlbench version was accepted:\n${out}${err}")
endif()

# The suite names the plugin relative to itself.
file(WRITE ${WORK_DIR}/suite.json [=[
{
  "name": "plugin-suite",
  "plugins": ["example/super_twisting.so"],
  "defaults": {"disturbance": {"type": "paper"}, "initial_state": {"q": [1, 1], "dq": [0.1, 0.1]},
               "horizon": 4},
  "runs": [
    {"id": "st", "controller": {"type": "super-twisting"}},
    {"id": "st-stiff", "controller": {"type": "super-twisting", "params": {"k1": 8, "k2": 10}}},
    {"id": "smc", "controller": {"type": "smc"}},
    {"id": "aptbc", "controller": {"type": "aptbc"}}
  ]
}
]=])
run(${prefix}/bin/ctrlbench run ${WORK_DIR}/suite.json --out ${WORK_DIR}/out --quiet --allow-suite-plugins)
file(READ ${WORK_DIR}/out/report.json report)
string(JSON run_count LENGTH "${report}" runs)
if(NOT run_count EQUAL 4)
  message(FATAL_ERROR "expected 4 runs in the report, got ${run_count}")
endif()
math(EXPR last "${run_count} - 1")
foreach(i RANGE ${last})
  string(JSON status GET "${report}" runs ${i} status)
  string(JSON type GET "${report}" runs ${i} controller type)
  if(NOT status STREQUAL "ok")
    message(FATAL_ERROR "run ${i} (${type}) ended ${status}")
  endif()
endforeach()
string(JSON first_type GET "${report}" runs 0 controller type)
string(JSON plugin_hash GET "${report}" provenance plugins 0 sha256)
string(JSON plugin_controller GET "${report}" provenance plugins 0 controllers 0)
file(SHA256 ${plugin} expected_hash)
if(NOT first_type STREQUAL "super-twisting" OR NOT plugin_hash STREQUAL expected_hash
   OR NOT plugin_controller STREQUAL "super-twisting")
  message(FATAL_ERROR "the report does not record the plugin run and the plugin's SHA-256")
endif()
message(STATUS "installed, built the example, checked it, ran it next to built-ins:\n${last_output}")

# `ctrlbench new-plugin`: the generated project builds against the installed package, passes
# check-plugin, and its suite runs next to aptbc, free and with an actuator limit.
run(${prefix}/bin/ctrlbench new-plugin my-pid --dir ${WORK_DIR}/my-pid)
run(${CMAKE_COMMAND} -S ${WORK_DIR}/my-pid -B ${WORK_DIR}/my-pid/build -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/my-pid/build)
run(${prefix}/bin/ctrlbench check-plugin ${WORK_DIR}/my-pid/build/my_pid.so)
if(NOT last_output MATCHES "all checks passed" OR last_output MATCHES "\\[warn\\]")
  message(FATAL_ERROR "the generated plugin did not pass check-plugin cleanly:\n${last_output}")
endif()
run(${prefix}/bin/ctrlbench run ${WORK_DIR}/my-pid/suite.json --allow-suite-plugins
    --out ${WORK_DIR}/my-pid/results --quiet)
file(READ ${WORK_DIR}/my-pid/results/report.json generated_report)
string(JSON generated_runs LENGTH "${generated_report}" runs)
if(NOT generated_runs EQUAL 4)
  message(FATAL_ERROR "the generated suite has ${generated_runs} runs, expected 4")
endif()
foreach(i RANGE 3)
  string(JSON status GET "${generated_report}" runs ${i} status)
  string(JSON id GET "${generated_report}" runs ${i} id)
  if(NOT status STREQUAL "ok")
    message(FATAL_ERROR "generated suite: run ${id} is ${status}")
  endif()
endforeach()
# The limited run saturates: its peak torque is the limit.
string(JSON peak GET "${generated_report}" runs 1 metrics peak_torque max)
if(NOT peak STREQUAL "50.0")
  message(FATAL_ERROR "my-pid-limited: peak torque ${peak}, expected the 50 N m limit")
endif()
# A second new-plugin into the same folder writes nothing.
execute_process(COMMAND ${prefix}/bin/ctrlbench new-plugin my-pid --dir ${WORK_DIR}/my-pid
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "exists and is not an empty folder")
  message(FATAL_ERROR "new-plugin into a used folder: exit ${code}: ${err}")
endif()
# Names whose class would be one of ctrlbench's own types without the generated suffix, and a
# built-in's name, which is refused.
foreach(awkward parameter-schema rigid-body-model)
  run(${prefix}/bin/ctrlbench new-plugin ${awkward} --dir ${WORK_DIR}/${awkward})
  run(${CMAKE_COMMAND} -S ${WORK_DIR}/${awkward} -B ${WORK_DIR}/${awkward}/build
      -DCMAKE_PREFIX_PATH=${prefix})
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/${awkward}/build)
  string(REPLACE "-" "_" awkward_library ${awkward})
  run(${prefix}/bin/ctrlbench check-plugin ${WORK_DIR}/${awkward}/build/${awkward_library}.so)
  if(NOT last_output MATCHES "all checks passed")
    message(FATAL_ERROR "new-plugin ${awkward}: check-plugin failed:\n${last_output}")
  endif()
endforeach()
execute_process(COMMAND ${prefix}/bin/ctrlbench new-plugin pd --dir ${WORK_DIR}/builtin-name
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "a name no built-in controller has" OR EXISTS ${WORK_DIR}/builtin-name)
  message(FATAL_ERROR "new-plugin pd: exit ${code}: ${err}")
endif()
message(STATUS "new-plugin: the generated project builds, checks and runs")
