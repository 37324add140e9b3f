# framework/runtime: the pipeline builder, clocks and the run loop (its commit check is the SDK's
# foresight/commit_check.hpp).
# Depends on: every other framework module (world, tracking, comm, metrics, loader, config).
add_library(foresight_runtime STATIC
  clock.cpp cpu_time.cpp seeds.cpp final_approach.cpp pipeline.cpp input_digest.cpp run_loop.cpp
  output_folder.cpp plan_workers.cpp)
target_include_directories(foresight_runtime PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_runtime
  PUBLIC Foresight::sdk foresight_config foresight_loader foresight_world foresight_tracking
         foresight_comm foresight_metrics
  PRIVATE spdlog::spdlog fmt::fmt Threads::Threads foresight_warnings)

foresight_add_test(runtime_test
  SOURCES seeds_test.cpp run_loop_test.cpp run_limits_test.cpp output_folder_test.cpp
          final_approach_test.cpp plan_workers_test.cpp
  LIBS foresight_runtime
  THREAD_TESTS "RunLoopThreads.*:PlanWorkers.*")
