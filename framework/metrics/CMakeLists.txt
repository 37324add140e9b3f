# framework/metrics: one run's metrics with the paper's definitions (docs/benchmarks.md), from
# the true motion of agents and obstacles. Depends on the SDK only.
add_library(foresight_metrics STATIC run_metrics_recorder.cpp contact_scan.cpp agent_pairs.cpp)
target_include_directories(foresight_metrics PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_metrics PUBLIC Foresight::sdk PRIVATE foresight_warnings)

foresight_add_test(metrics_test
  SOURCES contact_scan_test.cpp run_metrics_recorder_test.cpp agent_pairs_test.cpp
  LIBS foresight_metrics)

foresight_add_benchmark(metrics_benchmark SOURCES run_metrics_recorder_benchmark.cpp
  LIBS foresight_metrics)
