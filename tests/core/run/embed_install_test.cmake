# The library API from outside the tree, as a user embeds it:
#   1. install ctrlbench (the build in BUILD_DIR) into a temporary prefix;
#   2. configure and build examples/embed against that prefix, as its README says;
#   3. run it: the paper's run built in code, run in memory, its metrics printed;
#   4. its numbers are the paper suite's: the same run through `ctrlbench run` gives the same
#      settling time and peak torque in report.json.
include(${CMAKE_CURRENT_LIST_DIR}/../../support/run_checked.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed include/ctrlbench/core/run/run_api.hpp include/ctrlbench/core/sim/simulator.hpp
        lib/libctrlbench.a lib/libctrlbench_core.a)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embed -B ${WORK_DIR}/embed
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/embed)
run(${WORK_DIR}/embed/embed)
set(embedded "${last_output}")
if(NOT embedded MATCHES "run aptbc-ic-1.0: ok")
  message(FATAL_ERROR "the embedded run did not finish ok:\n${embedded}")
endif()

# The same run from the shipped suite, through the command.
run(${prefix}/bin/ctrlbench run ${SOURCE_DIR}/benchmarks/suites/paper.json --only ic-1.0
    --out ${WORK_DIR}/out --quiet)
file(READ ${WORK_DIR}/out/report.json report)
string(JSON settling GET "${report}" runs 0 metrics settling_time 0 max)
string(JSON peak GET "${report}" runs 0 metrics peak_torque max)
foreach(pair "settling_time@0.01;${settling}" "peak_torque;${peak}")
  list(GET pair 0 name)
  list(GET pair 1 value)
  # embed prints %.6g; the report holds the full double.
  execute_process(COMMAND printf "%.6g" ${value} OUTPUT_VARIABLE expected)
  if(NOT embedded MATCHES "${name} +${expected} ")
    message(FATAL_ERROR "embed printed another ${name} than the suite's ${expected}:\n${embedded}")
  endif()
endforeach()
message(STATUS "installed, built examples/embed, ran it, same numbers as the suite:\n${embedded}")
