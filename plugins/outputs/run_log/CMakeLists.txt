# plugins/outputs/run_log: a CSV per run of truth, measurements, forecasts and plans, and JSON
# summaries of the run's metrics.
add_library(foresight_run_log_core STATIC
  run_log.cpp run_log_rows.cpp run_summary.cpp buffered_file.cpp candidate_rows.cpp geometry_rows.cpp run_info.cpp)
target_include_directories(foresight_run_log_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_run_log_core
  PUBLIC Foresight::sdk nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt foresight_warnings)
set_target_properties(foresight_run_log_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_run_log SOURCES plugin.cpp LIBS foresight_run_log_core)

foresight_add_test(run_log_test SOURCES run_log_test.cpp
  LIBS foresight_run_log_core Foresight::sdk_testing)
