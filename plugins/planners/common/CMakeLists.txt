# plugins/planners/common: header-only helpers shared by the built-in planners' benchmarks (SDK
# and Google Benchmark only).
add_library(foresight_planner_common INTERFACE)
target_include_directories(foresight_planner_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_planner_common INTERFACE Foresight::sdk)
