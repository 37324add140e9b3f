# The bench command end to end: configs/bench/smoke.yaml as CI runs it, determinism over --jobs,
# --threads (bench_threads_test), shards and merge, resume, Ctrl-C, runs that crash, hang or fail
# (fixture planners), and the run logs kept for foresight view (--keep-logs, kept_logs_test.cpp).
set(BENCH_FIXTURES "${PROJECT_BINARY_DIR}/tests/bench_fixtures")
add_library(unruly_planners MODULE fixtures/unruly_planners.cpp)
target_link_libraries(unruly_planners PRIVATE Foresight::sdk foresight_warnings)
set_target_properties(unruly_planners PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${BENCH_FIXTURES}")

# One planner in two builds (versions 1.0.0 and 1.1.0), each in a folder of its own: a plugin
# rebuilt between two runs of a bench.
foreach(version 1.0.0 1.1.0)
  string(REPLACE "." "_" suffix "${version}")
  add_library(versioned_planner_${suffix} MODULE fixtures/versioned_planner.cpp)
  target_link_libraries(versioned_planner_${suffix} PRIVATE Foresight::sdk foresight_warnings)
  target_compile_definitions(versioned_planner_${suffix} PRIVATE FIXTURE_VERSION="${version}")
  set_target_properties(versioned_planner_${suffix} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                        OUTPUT_NAME versioned_planner
                        LIBRARY_OUTPUT_DIRECTORY "${BENCH_FIXTURES}/version-${version}")
endforeach()

foresight_add_test(bench_command_test SOURCES bench_command_test.cpp kept_logs_test.cpp LIBS foresight_bench)
target_compile_definitions(bench_command_test PRIVATE FORESIGHT_BENCH_FIXTURES="${BENCH_FIXTURES}")
add_dependencies(bench_command_test unruly_planners versioned_planner_1_0_0 versioned_planner_1_1_0
                 foresight_mader foresight_kf_cv foresight_hold_last
                 foresight_oracle foresight_sim_mocap foresight_run_log)

# The thread-count test on its own, with only the plugins tests/bench/configs/swarm_swap.yaml loads
# (foresight_mader holds mader and rmader): the ThreadSanitizer pass builds just this.
foresight_add_test(bench_threads_test SOURCES thread_count_test.cpp LIBS foresight_bench
                   THREAD_TESTS "*")
add_dependencies(bench_threads_test foresight_mader foresight_kf_cv foresight_sim_mocap
                 foresight_run_log)
