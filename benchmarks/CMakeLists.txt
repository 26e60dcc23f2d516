find_package(benchmark REQUIRED)

# Recorded runs and the shipped arms, shared by the benchmarks and the update replayer.
add_library(ctrlbench_bench_support STATIC
  paper_fixture.cpp
  control_replay.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shipped_arms.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp)
target_include_directories(ctrlbench_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                          ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(ctrlbench_bench_support PUBLIC ctrlbench_app PRIVATE ctrlbench_warnings)
target_compile_definitions(ctrlbench_bench_support PUBLIC
  CTRLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CTRLBENCH_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(ctrlbench_benchmarks
  bench_main.cpp
  bench_control_update.cpp
  bench_csv_text.cpp
  bench_closed_loop.cpp
  bench_dynamics.cpp
  bench_paper_run_floor.cpp
  bench_transcendental_floor.cpp
  bench_sweep.cpp)
target_link_libraries(ctrlbench_benchmarks PRIVATE ctrlbench_bench_support benchmark::benchmark
                                                   ctrlbench_warnings)

# COUNT updates of one controller in one function, for callgrind (instructions_per_update.sh).
add_executable(ctrlbench_update_replay update_replay.cpp)
target_link_libraries(ctrlbench_update_replay PRIVATE ctrlbench_bench_support ctrlbench_warnings)
