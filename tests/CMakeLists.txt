if(CTRLBENCH_FUZZ)
  add_executable(ctrlbench_suite_fuzzer fuzz/suite_fuzzer.cpp)
  target_link_libraries(ctrlbench_suite_fuzzer PRIVATE ctrlbench_app ctrlbench_warnings)
  target_link_options(ctrlbench_suite_fuzzer PRIVATE -fsanitize=fuzzer)
  # Report reading (table, diff), results-file reading (--resume, merge), tuned.json and its
  # shards (table, html, plot, run --params, tune --merge) and history.jsonl (tune --resume,
  # --merge).
  foreach(fuzzer report results tuned history)
    add_executable(ctrlbench_${fuzzer}_fuzzer fuzz/${fuzzer}_fuzzer.cpp)
    target_link_libraries(ctrlbench_${fuzzer}_fuzzer PRIVATE ctrlbench_app ctrlbench_warnings)
    target_link_options(ctrlbench_${fuzzer}_fuzzer PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_executable(ctrlbench_urdf_fuzzer fuzz/urdf_fuzzer.cpp)
  target_link_libraries(ctrlbench_urdf_fuzzer PRIVATE ctrlbench_app ctrlbench_warnings)
  target_link_options(ctrlbench_urdf_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

find_package(Catch2 2 REQUIRED)
include(Catch)

# A run of the ctrlbench command, as a user meets it: its exit code and a pattern its output must
# match. It runs in the calling directory's build folder.
function(command_case test_name expected_code pattern)
  add_test(NAME ${test_name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED_CODE=${expected_code} "-DPATTERN=${pattern}"
            -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}
            "-DCOMMAND=$<TARGET_FILE:ctrlbench>;${ARGN}"
            -P ${PROJECT_SOURCE_DIR}/tests/app/expect_command.cmake)
endfunction()

# Controller plugins: the loader's error cases and the installed-package path.
add_subdirectory(plugins)
# The Python module (pytest), when it is built.
if(CTRLBENCH_HAS_PYTHON)
  add_subdirectory(python)
endif()

# The cases mirror the source tree: tests/core/sim/test_simulator.cpp tests core/sim/, and so on.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(FILTER test_sources EXCLUDE REGEX "/tests/(plugins|fuzz)/")
if(NOT CTRLBENCH_HAS_MUJOCO)
  list(FILTER test_sources EXCLUDE REGEX "/tests/plants/mujoco/")
endif()
add_executable(ctrlbench_tests ${test_sources}
  support/main.cpp
  support/test_controllers.cpp
  support/test_paths.cpp
  support/cli_command.cpp
  support/coreutils_sha256.cpp
  support/suite_runs.cpp
  support/free_response.cpp
  support/mdh_arm.cpp
  support/shipped_arms.cpp
  support/json_near.cpp
  support/model_terms.cpp
  support/second_order_response.cpp)
target_include_directories(ctrlbench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# main.cpp defines CATCH_CONFIG_MAIN before it includes Catch2, which a unity batch would have
# included already without it.
set_source_files_properties(support/main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(CTRLBENCH_PRECOMPILED_HEADERS)
  # Catch2 v2 is one large header that every test file includes. main.cpp defines
  # CATCH_CONFIG_MAIN before including it, so it compiles without the precompiled header.
  target_precompile_headers(ctrlbench_tests PRIVATE ${ctrlbench_heavy_headers}
                            <catch2/catch.hpp>)
  set_source_files_properties(support/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
# cairo decodes the figures' PNGs again (tests/reports/figures/test_figure_files.cpp).
target_link_libraries(ctrlbench_tests PRIVATE ctrlbench_app Catch2::Catch2 ctrlbench_warnings
                                              PkgConfig::ctrlbench_rsvg)
target_compile_definitions(ctrlbench_tests PRIVATE
  CTRLBENCH_TEST_PLUGIN="$<TARGET_FILE:test_super_twisting>"
  CTRLBENCH_PLANTED_PLUGIN="$<TARGET_FILE:test_planted_violation>"
  CTRLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CTRLBENCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Cases tagged [long] replay whole suites to check a claim about their results (the paper's
# claims, the bound check, job counts, determinism): the code they run is run by shorter cases
# too, so they carry the CTest label "long" and the others "unit": the sanitized pass of .ci/run
# runs "unit" only (docs/hardening.md, "Sanitizers").
# A unit case's timeout catches a hang, not slowness: the sanitizers' instrumentation makes
# the tunings and sweeps of some cases 5 to 10 times slower, so a sanitized build allows twice
# as long.
set(ctrlbench_unit_timeout 300)
if(CTRLBENCH_SANITIZE)
  set(ctrlbench_unit_timeout 600)
endif()
catch_discover_tests(ctrlbench_tests TEST_SPEC "~[long]"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES TIMEOUT ${ctrlbench_unit_timeout} LABELS unit)
# The long ones include tuning a shipped job again with its three replicates (the pareto front
# of aptbc: 4 to 5 minutes on two cores beside other tests).
catch_discover_tests(ctrlbench_tests TEST_SPEC "[long]"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES TIMEOUT 900 LABELS long)
# The library API from outside the tree: install, build examples/embed against the package, run
# it, and compare its numbers with the same run of the shipped suite.
add_test(NAME api.embed_example_installed
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed_install_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/run/embed_install_test.cmake)
set_tests_properties(api.embed_example_installed PROPERTIES TIMEOUT 600)
# No test case name may split into two CTest names (tests/case_names_check.sh).
add_test(NAME tests.case_names_fit_ctest
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/case_names_check.sh ${CMAKE_CURRENT_SOURCE_DIR})

# The executable itself, as a user calls it: the exit code and the files it leaves.
add_test(NAME cli.run_paper_only_ic-1.0
  COMMAND ${CMAKE_COMMAND}
    -DCTRLBENCH=$<TARGET_FILE:ctrlbench>
    -DSUITE=${PROJECT_SOURCE_DIR}/benchmarks/suites/paper.json
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_run_check.cmake)
add_test(NAME cli.bad_suite_exits_2
  COMMAND ctrlbench run ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_key.json
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_out)
set_tests_properties(cli.bad_suite_exits_2 PROPERTIES WILL_FAIL TRUE)


# Tables and report comparison through the command.
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Numbers on the command line are checked before anything runs: a NaN or infinite rate, and a
# negative or too large seed (CLI11 would read "-1" into an unsigned as 2^64 - 1).
command_case(cli.timing_passes_bounded 2 "--passes: 60000 passes over the 2001 recorded samples of run 'paper-scenario' are 120060000 timed updates, more than the limit of 50000000"
  timing --controller pd --passes 60000)
command_case(cli.timing_rate_nan 2 "--rate: 'nan' is not a control rate; allowed: a number of Hz, 0 < RATE <= 1e9"
  timing --controller pd --rate nan)
command_case(cli.timing_rate_infinite 2 "--rate: '1e400' is not a control rate"
  timing --controller pd --rate 1e400)
command_case(cli.compare_seed_negative 2 "--seed: '-1' is not a seed; allowed: a whole number 0 <= SEED < 2.64"
  compare ${CMAKE_CURRENT_SOURCE_DIR}/data/small_report.json --baseline pd --metric itae --seed -1)
command_case(cli.compare_seed_past_2_64 2 "--seed: '18446744073709551616' is not a seed"
  compare ${CMAKE_CURRENT_SOURCE_DIR}/data/small_report.json --baseline pd --metric itae --seed 18446744073709551616)
command_case(cli.compare_metric_twice 2 "--metric: 'itae' is named twice; allowed: each metric once"
  compare ${CMAKE_CURRENT_SOURCE_DIR}/data/small_report.json --baseline pd --metric itae --metric peak_torque --metric itae)
command_case(cli.compare_tuned_file 2 "tuned.json: a tuned.json has no per-case values to pair with a baseline"
  compare ${PROJECT_SOURCE_DIR}/benchmarks/tuned/fair-compare/tuned.json --baseline pd --metric itae)
# describe in text says what --json says: the length, unit, range and choices of a parameter.
command_case(cli.describe_text_has_units 0
  "kp  number list, one per joint .or one number for all.  .N m/rad.[^a-z]+default 60.0. kp > 0"
  describe pd)
command_case(cli.describe_text_has_choices 0 "boundary_layer  string[^a-z]+default .sat.. allowed: sat, tanh"
  describe smc)
command_case(cli.new_plugin_bad_name 2 "'Bad_Name' cannot name a controller. allowed: a name starting with a-z"
  new-plugin Bad_Name --dir ${CMAKE_CURRENT_BINARY_DIR}/new_plugin_bad)
command_case(cli.new_plugin_builtin_name 2 "'aptbc' cannot name a controller. allowed: a name no built-in controller has"
  new-plugin aptbc --dir ${CMAKE_CURRENT_BINARY_DIR}/new_plugin_builtin)
file(REMOVE ${CMAKE_CURRENT_BINARY_DIR}/new_plugin_dangling)
file(CREATE_LINK ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder ${CMAKE_CURRENT_BINARY_DIR}/new_plugin_dangling SYMBOLIC)
command_case(cli.new_plugin_dangling_dir 2 "new_plugin_dangling is a symbolic link to nothing; allowed: a new or empty folder"
  new-plugin fine-name --dir ${CMAKE_CURRENT_BINARY_DIR}/new_plugin_dangling)
command_case(cli.table_latex 0 "toprule.*textbf" table ${data}/small_report.json --format latex)
command_case(cli.table_unknown_metric 2 "--metrics: unknown metric 'energy'"
  table ${data}/small_report.json --metrics energy)
command_case(cli.table_not_a_report 2 "unknown_key.json: schema: not a ctrlbench report"
  table ${data}/unknown_key.json)
command_case(cli.diff_same 0 "no metric got worse by more than 5 %"
  diff ${data}/small_report.json ${data}/small_report.json)
command_case(cli.diff_regression 1 "a-1 . peak_torque . 10.00 . 11.00 . .10.00 % . WORSE"
  diff ${data}/small_report.json ${data}/small_report_regressed.json)
command_case(cli.diff_within_tolerance 0 "within tolerance"
  diff ${data}/small_report.json ${data}/small_report_regressed.json --tolerance 0.2)

# Figures (SVG, PDF, PNG) and the web page through the commands.
add_test(NAME cli.figures_and_web_page
  COMMAND ${CMAKE_COMMAND} -DCTRLBENCH=$<TARGET_FILE:ctrlbench> -DSUITE=${data}/figures_suite.json
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/figures_out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/figures_check.cmake)
# The shipped reports' web pages in headless Chromium (chromium, chromium-driver and
# python3-selenium, which .ci/bootstrap installs): no console error, every chart drawn, every
# link resolved, every table with its rows, with and without JavaScript; screenshots in
# web_page_screenshots/ of the build folder.
add_test(NAME reports.web_page_in_browser
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/reports/web/test_web_page_browser.py)
set_tests_properties(reports.web_page_in_browser PROPERTIES
  LABELS browser TIMEOUT 900
  ENVIRONMENT "CTRLBENCH_EXECUTABLE=$<TARGET_FILE:ctrlbench>;CTRLBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};CTRLBENCH_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
command_case(cli.plot_not_a_report 2 "not a ctrlbench report" plot ${data}/unknown_key.json)
command_case(cli.plot_unknown_format 2 "--formats: unknown figure format 'eps'; allowed: a comma-separated list of svg, pdf, png"
  plot ${data}/small_report.json --out ${CMAKE_CURRENT_BINARY_DIR}/refused_figures --formats svg,eps)
add_test(NAME cli.latex_table_compiles
  COMMAND ${CMAKE_COMMAND} -DCTRLBENCH=$<TARGET_FILE:ctrlbench> -DREPORT=${data}/small_report.json
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/latex_out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/latex_check.cmake)
set_tests_properties(cli.latex_table_compiles PROPERTIES SKIP_REGULAR_EXPRESSION "pdflatex not found")

# Sweeps: a killed run resumed, and the suite over MPI ranks, against an uninterrupted threaded run.
add_test(NAME cli.sweep_resume_after_kill
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/resume_after_kill.sh $<TARGET_FILE:ctrlbench>
          ${data}/sweep_small.json ${CMAKE_CURRENT_BINARY_DIR}/kill_out)
if(CTRLBENCH_HAS_MPI)
  add_test(NAME cli.sweep_mpi_two_ranks
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/mpi_check.sh ${MPIEXEC_EXECUTABLE}
            $<TARGET_FILE:ctrlbench> ${data}/sweep_small.json ${CMAKE_CURRENT_BINARY_DIR}/mpi_out)
  add_test(NAME cli.tune_mpi_two_ranks
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/tune_mpi_check.sh ${MPIEXEC_EXECUTABLE}
            $<TARGET_FILE:ctrlbench> ${data}/tuning_sections.json
            ${CMAKE_CURRENT_BINARY_DIR}/tune_mpi_out)
  add_test(NAME cli.falsify_mpi_two_ranks
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/falsify_mpi_check.sh ${MPIEXEC_EXECUTABLE}
            $<TARGET_FILE:ctrlbench> ${data}/falsify_section.json
            ${CMAKE_CURRENT_BINARY_DIR}/falsify_mpi_out)
  # A warm-started budget front: each controller's front is one unit, run in order on one rank.
  add_test(NAME cli.tune_mpi_front_two_ranks
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/tune_mpi_check.sh ${MPIEXEC_EXECUTABLE}
            $<TARGET_FILE:ctrlbench> ${data}/tuning_known_front.json
            ${CMAKE_CURRENT_BINARY_DIR}/tune_mpi_front_out)
else()
  command_case(cli.mpi_refused_without_mpi 2 "built without MPI"
    run ${data}/sweep_small.json --mpi)
  command_case(cli.tune_mpi_refused_without_mpi 2 "built without MPI"
    tune ${data}/tuning_sections.json --mpi)
endif()
add_test(NAME cli.kill_while_writing
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/kill_while_writing.sh $<TARGET_FILE:ctrlbench>
          ${data}/sweep_small.json ${CMAKE_CURRENT_BINARY_DIR}/kill_writing_out)
# The output folder removed while a suite runs: exit 1, the missing output named.
add_test(NAME cli.output_removed_while_running
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/remove_out_while_running.sh $<TARGET_FILE:ctrlbench>
          ${data}/sweep_small.json ${CMAKE_CURRENT_BINARY_DIR}/removed_out)
# The same suite by a relative and by an absolute path: the same report, byte for byte.
add_test(NAME cli.report_same_bytes_any_suite_path
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/same_report_any_path.sh $<TARGET_FILE:ctrlbench>
          ${data}/figures_suite.json ${CMAKE_CURRENT_BINARY_DIR}/any_path_out)
# One SIGTERM or SIGINT stops the runs in flight within a second; --resume gives the same report.
add_test(NAME cli.signal_stops_runs_in_flight
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/stop_on_sigterm.sh $<TARGET_FILE:ctrlbench>
          ${CMAKE_CURRENT_BINARY_DIR}/sigterm_out)
# A second process on a held output folder is refused with the holder's PID.
add_test(NAME cli.output_folder_lock
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/output_folder_lock.sh $<TARGET_FILE:ctrlbench>
          ${CMAKE_CURRENT_BINARY_DIR}/lock_out)
# A FIFO as any input file is refused at once, --dry-run included.
add_test(NAME cli.fifo_inputs_refused
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/fifo_inputs.sh $<TARGET_FILE:ctrlbench>
          ${CMAKE_CURRENT_BINARY_DIR}/fifo_out)
# An output path that is not a regular file, or whose folder is missing, is refused and left as
# it is; a write past the file-size limit exits 1 and keeps the old file.
add_test(NAME cli.output_paths
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/output_paths.sh $<TARGET_FILE:ctrlbench>
          ${CMAKE_CURRENT_BINARY_DIR}/output_paths_out)
# A document too large for the memory the process may use: exit 1 before it is parsed.
add_test(NAME cli.memory_limit
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/memory_limit.sh $<TARGET_FILE:ctrlbench>
          ${CMAKE_CURRENT_BINARY_DIR}/memory_limit_out)

# The published suite schema against the shipped suites and the bad-input corpus
# (python3-jsonschema, which .ci/bootstrap installs).
add_test(NAME schema.shipped_suites_and_corpus
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/schema_check.py ${PROJECT_SOURCE_DIR})

# The repository stands alone: no file cites a source outside it, and every repository path a
# file names exists (python3 standard library only).
add_test(NAME docs.repository_references
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/repository_references_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.repository_references PROPERTIES LABELS docs)

# The library's layers include only downward, and the check that the build runs says so when one
# does not (pytest, Debian python3-pytest).
add_test(NAME core.layers_include_only_downward
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/test_check_layers.py)
set_tests_properties(core.layers_include_only_downward PROPERTIES LABELS unit
  ENVIRONMENT "CTRLBENCH_LAYERS_TABLE=${PROJECT_BINARY_DIR}/layers.json")

# The command-line app includes the library API's umbrella headers only.
add_test(NAME app.uses_only_the_library_api
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/app_layering_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(app.uses_only_the_library_api PROPERTIES LABELS unit)

# The Numba and NumPy peers of the paper run compute the run ctrlbench computes: q over the whole
# 1 ms log within 1e-9 rad (python3-numba for Debian's python3, which .ci/bootstrap installs).
add_test(NAME peers.agree_with_ctrlbench
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/benchmarks/peers/compare_peers.py
          --build ${PROJECT_BINARY_DIR} --check-only)
set_tests_properties(peers.agree_with_ctrlbench PROPERTIES TIMEOUT 300)
