# framework/bench: the bench command: a sweep of runs over algorithms, motions, speeds, noise and
# seeds, each run in its own process; results directories that resume and merge; the paper's
# tables with Wilson intervals and McNemar tests. docs/benchmarks.md, "The bench command".
# Depends on: runtime (and through it config, loader, world), nlohmann-json, fmt.
add_library(foresight_bench STATIC
  bench_plan.cpp
  run_record.cpp
  statistics.cpp
  bench_summary.cpp
  process_pool.cpp
  progress.cpp
  bench_directory.cpp
  bench_runner.cpp
  kept_logs.cpp)
target_include_directories(foresight_bench PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_bench
  PUBLIC foresight_runtime
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt foresight_warnings)

foresight_add_test(bench_test
  SOURCES statistics_test.cpp run_record_test.cpp bench_plan_test.cpp bench_summary_test.cpp process_pool_test.cpp
          kept_logs_test.cpp
  LIBS foresight_bench fmt::fmt)
