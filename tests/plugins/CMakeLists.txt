# Plugins for the loader tests: the example controller built in the tree, and broken ones, one
# per way a plugin can be refused.
ctrlbench_add_controller_plugin(test_super_twisting
  ${PROJECT_SOURCE_DIR}/examples/super_twisting/super_twisting.cpp)
ctrlbench_add_controller_plugin(test_clashing_name clashing_name.cpp)
ctrlbench_add_controller_plugin(test_throwing_factory throwing_factory.cpp)
ctrlbench_add_controller_plugin(test_allocating_update allocating_update.cpp)
ctrlbench_add_controller_plugin(test_throwing_compute throwing_compute.cpp)
ctrlbench_add_controller_plugin(test_csv_breaking_names csv_breaking_names.cpp)
ctrlbench_add_controller_plugin(test_planted_violation planted_violation.cpp)
add_library(test_no_entry MODULE no_entry.cpp)
foreach(kind ABI FINGERPRINT)
  string(TOLOWER ${kind} lower)
  add_library(test_broken_${lower} MODULE broken_descriptor.cpp)
  target_link_libraries(test_broken_${lower} PRIVATE ctrlbench::core)
  target_compile_definitions(test_broken_${lower} PRIVATE BROKEN_${kind}=1)
endforeach()
set(test_plugins test_super_twisting test_clashing_name test_throwing_factory
    test_allocating_update test_throwing_compute test_csv_breaking_names test_planted_violation
    test_no_entry test_broken_abi test_broken_fingerprint)
set_target_properties(${test_plugins} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                                 ${CMAKE_CURRENT_BINARY_DIR})
foreach(plugin IN LISTS test_plugins)
  target_link_libraries(${plugin} PRIVATE ctrlbench_warnings)
endforeach()

# Each case through the ctrlbench command (command_case, tests/CMakeLists.txt).

set(dir ${CMAKE_CURRENT_BINARY_DIR})
command_case(plugin.missing_file 2 "no such plugin file" list controllers --plugin ${dir}/absent.so)
command_case(plugin.not_a_shared_library 2 "cannot load the plugin.*not a shared library"
  list controllers --plugin ${CMAKE_CURRENT_SOURCE_DIR}/not_a_library.so)
command_case(plugin.no_entry_point 2 "no entry point ctrlbench_plugin_v4"
  list controllers --plugin ${dir}/test_no_entry.so)
command_case(plugin.abi_mismatch 2 "plugin ABI version 5, this ctrlbench has 4"
  list controllers --plugin ${dir}/test_broken_abi.so)
command_case(plugin.fingerprint_mismatch 2 "differs from this ctrlbench's in fields: 'gcc 1.0' against 'gcc [^']+', 'libstdc.. 1' against 'libstdc.. [^']+', 'nothing' against 'C.. [0-9]+', 'Eigen 2.0.0' against 'Eigen 3[^']+', 'nothing' against 'EIGEN_MAX_ALIGN_BYTES [0-9]+'.*built with .gcc 1.0. libstdc.. 1. Eigen 2.0.0., this ctrlbench with .gcc"
  list controllers --plugin ${dir}/test_broken_fingerprint.so)
command_case(plugin.name_clash 2 "controller 'pd' clashes with the built-in one"
  list controllers --plugin ${dir}/test_clashing_name.so)
command_case(plugin.factory_throws 2 "cannot create controller 'throws-on-create': the factory of 'throws-on-create' threw: out of licences"
  list controllers --plugin ${dir}/test_throwing_factory.so)
command_case(plugin.unknown_name_in_search_path 2 "no plugin of that name in CTRLBENCH_PLUGIN_PATH"
  list controllers --plugin no-such-plugin)
file(WRITE ${dir}/broken_plugin_suite.json "{\"plugins\": [\"${dir}/test_no_entry.so\"], \"runs\": [{\"id\": \"never\", \"controller\": {\"type\": \"pd\"}, \"initial_state\": {\"q\": [1, 1]}}]}\n")
command_case(plugin.suite_names_a_broken_plugin 2 "broken_plugin_suite.json:1: plugins.0.: .*test_no_entry.so: no entry point"
  run ${dir}/broken_plugin_suite.json --out ${dir}/broken_out --allow-suite-plugins)
# Without --allow-suite-plugins the suite's plugin is refused before it is loaded; under --dry-run
# it is never loaded (this one would fail to load: "no entry point"), and a note says so.
command_case(plugin.suite_plugin_needs_consent 2 "broken_plugin_suite.json:1: plugins.0.: loading a plugin named by a suite file runs its code .*allowed: pass --allow-suite-plugins"
  run ${dir}/broken_plugin_suite.json --out ${dir}/consent_out)
command_case(plugin.suite_plugin_not_loaded_under_dry_run 0 "note: plugin '[^']*test_no_entry.so' not loaded: --dry-run runs no plugin code.*selected: 1 runs"
  run ${dir}/broken_plugin_suite.json --out ${dir}/dry_out --allow-suite-plugins --dry-run)
# A plugin the command line loaded needs no consent when the suite names it too.
file(WRITE ${dir}/plugin_suite.json "{\"plugins\": [\"${dir}/test_super_twisting.so\"], \"runs\": [{\"id\": \"st\", \"controller\": {\"type\": \"super-twisting\"}, \"initial_state\": {\"q\": [1, 1]}, \"horizon\": 1}]}\n")
command_case(plugin.suite_plugin_loaded_by_command_line 0 "selected: 1 runs.*st +controller super-twisting"
  run ${dir}/plugin_suite.json --plugin ${dir}/test_super_twisting.so --dry-run)
command_case(plugin.device_refused 2 "/dev/zero: not a regular file .it is a character device.; allowed: a regular file of at most 1073741824 bytes"
  list controllers --plugin /dev/zero)
file(WRITE ${dir}/plugins_not_a_list.json "{\"plugins\": \"x.so\", \"runs\": [{\"id\": \"r\", \"controller\": {\"type\": \"pd\"}, \"initial_state\": {\"q\": [1, 1]}}]}\n")
command_case(plugin.suite_plugins_not_a_list 2 "plugins_not_a_list.json:1: plugins: expected an array of plugin paths or names, got string"
  run ${dir}/plugins_not_a_list.json --out ${dir}/not_a_list_out)
command_case(plugin.listed_with_origin 0 "super-twisting +.*test_super_twisting.so"
  list controllers --plugin ${dir}/test_super_twisting.so)
command_case(plugin.described 0 "super-twisting: super-twisting second-order.*internal states: w1, w2.*k2"
  describe super-twisting --plugin ${dir}/test_super_twisting.so)
command_case(plugin.described_as_json 0 "declared_bound_with_defaults.*internal_states[^w]*w1.*origin[^,]*test_super_twisting.so"
  describe super-twisting --json --plugin ${dir}/test_super_twisting.so)
command_case(plugin.check_passes 0 "all checks passed" check-plugin ${dir}/test_super_twisting.so)
command_case(plugin.check_finds_allocation 1 "FAIL. compute.. makes no heap allocation .200 calls.: 200 allocations"
  check-plugin ${dir}/test_allocating_update.so)
add_test(NAME plugin.check_compute_throws_through_pipe
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_through_pipe.sh $<TARGET_FILE:ctrlbench>
          ${dir}/test_throwing_compute.so)
set_tests_properties(plugin.unknown_name_in_search_path PROPERTIES
  ENVIRONMENT "CTRLBENCH_PLUGIN_PATH=${dir}")

# Found by name through CTRLBENCH_PLUGIN_PATH.
add_test(NAME plugin.found_in_search_path
  COMMAND ctrlbench describe super-twisting --plugin test_super_twisting)
set_tests_properties(plugin.found_in_search_path PROPERTIES
  ENVIRONMENT "CTRLBENCH_PLUGIN_PATH=/nonexistent:${dir}" PASS_REGULAR_EXPRESSION "super-twisting")

# The whole user path: install ctrlbench, build the example against the installed package, check
# it, run a suite that uses it next to built-ins, and read the report.
add_test(NAME plugin.install_build_check_run
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${dir}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(plugin.install_build_check_run PROPERTIES TIMEOUT 600)

# An allocating compute() during `ctrlbench run`: counted per run, warned about, never fatal.
add_test(NAME plugin.allocation_counted_in_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/allocation_in_run.sh $<TARGET_FILE:ctrlbench>
          ${dir}/test_allocating_update.so ${dir}/allocation_in_run)

# `ctrlbench timing` on updates of known cost, allocations and build (tests/plugins/timing_check.sh).
ctrlbench_add_controller_plugin(test_spinning_update spinning_update.cpp)
ctrlbench_add_controller_plugin(test_spinning_update_o0 spinning_update.cpp)
target_compile_options(test_spinning_update_o0 PRIVATE -O0)
set_target_properties(test_spinning_update test_spinning_update_o0 PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(test_spinning_update PRIVATE ctrlbench_warnings)
target_link_libraries(test_spinning_update_o0 PRIVATE ctrlbench_warnings)
add_test(NAME cli.timing_known_updates
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/timing_check.sh $<TARGET_FILE:ctrlbench>
          ${dir}/test_spinning_update.so ${dir}/test_spinning_update_o0.so
          ${dir}/test_allocating_update.so ${dir}/timing_check)

# A controller that throws in compute() from t = 0.25 s: the run is an error that says when.
file(WRITE ${dir}/throwing_run.json "{\"name\": \"throwing\", \"defaults\": {\"plant\": {\"type\": \"two-link-arm\"}, \"reference\": {\"type\": \"paper\"}, \"horizon\": 1, \"integrator\": {\"type\": \"rk4\", \"dt\": 1e-3}, \"log_period\": 1e-2}, \"runs\": [{\"id\": \"throws\", \"controller\": {\"type\": \"throwing-pd\"}, \"initial_state\": {\"q\": [1, 1]}}]}\n")
command_case(plugin.compute_throw_recorded_with_time 1
  "throws error: controller 'throwing-pd' threw in compute.. at t = 0.25 s: the update gave up"
  run ${dir}/throwing_run.json --out ${dir}/throwing_run_out --plugin ${dir}/test_throwing_compute.so --force)
# `timing` of that controller reports the throw and times nothing: the verdict needs the whole run.
command_case(plugin.timing_of_throwing_controller 1
  "error: throws: run 'throws' ended in status 'error' before its horizon of 1 s .controller 'throwing-pd' threw in compute.. at t = 0.25 s: the update gave up.: timing replays a whole run"
  timing ${dir}/throwing_run.json --plugin ${dir}/test_throwing_compute.so)
# Signal names that would break the CSV: check-plugin fails them, and a run is an error naming one.
command_case(plugin.csv_breaking_names_checked 1
  "\\[FAIL\\] state and signal names are labels .columns of the CSV.: signal name 'gain,raw' of controller 'csv-breaking-names': byte 5 is ','"
  check-plugin ${dir}/test_csv_breaking_names.so)
file(WRITE ${dir}/csv_names_run.json "{\"name\": \"csv-names\", \"runs\": [{\"id\": \"names\", \"controller\": {\"type\": \"csv-breaking-names\"}, \"initial_state\": {\"q\": [1, 1]}, \"horizon\": 0.1, \"integrator\": {\"dt\": 1e-3}}]}\n")
command_case(plugin.csv_breaking_names_run 1
  "names error: signal name 'gain,raw' of controller 'csv-breaking-names': byte 5 is ','; allowed: letters, digits"
  run ${dir}/csv_names_run.json --out ${dir}/csv_names_out --plugin ${dir}/test_csv_breaking_names.so --force)
# A plugin's controller named without its plugin: the message says how to load it.
command_case(plugin.unknown_controller_hint 2
  "unknown controller 'throwing-pd'.*needs its plugin loaded: --plugin FILE, the suite's .plugins. list, or a name found in CTRLBENCH_PLUGIN_PATH"
  run ${dir}/throwing_run.json --out ${dir}/throwing_run_unloaded)

# The declared actuator limits reach configure() as design information: a controller that
# commands its limit has exactly that peak torque per joint (and 0 without a limit).
ctrlbench_add_controller_plugin(test_limit_echo limit_echo.cpp)
set_target_properties(test_limit_echo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(test_limit_echo PRIVATE ctrlbench_warnings)
file(WRITE ${dir}/limit_echo.json "{\"name\": \"limits\", \"defaults\": {\"plant\": {\"type\": \"two-link-arm\"}, \"reference\": {\"type\": \"paper\"}, \"horizon\": 0.1, \"integrator\": {\"type\": \"rk4\", \"dt\": 1e-3}, \"log_period\": 1e-2, \"controller\": {\"type\": \"limit-echo\"}, \"initial_state\": {\"q\": [1, 1]}}, \"runs\": [{\"id\": \"limited\", \"actuator\": {\"torque_limit\": [7, 3]}}, {\"id\": \"free\"}]}\n")
add_test(NAME plugin.design_limits_reach_configure
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/design_limits_check.sh $<TARGET_FILE:ctrlbench>
          ${dir}/test_limit_echo.so ${dir}/limit_echo.json ${dir}/limit_echo_out)

# tuned.json names where each tuned controller came from: a plugin by file, SHA-256 and
# fingerprint, the others as built in (docs/tuning.md, "What to cite").
add_test(NAME plugin.tuned_origin_recorded
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tuned_origin_check.sh $<TARGET_FILE:ctrlbench>
          ${dir}/test_super_twisting.so ${dir}/tuned_origin_out)
