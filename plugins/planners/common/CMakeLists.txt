# plugins/planners/common: what the built-in planners share, with its include root here (never
# plugins/planners, which would put every planner's folder on its users' path):
#   spline/               foresight_planner_spline, the B-spline maths of mader, rmader and ego
#   evasion/              foresight_planner_evasion, the flight a planner falls back on when its
#                         replan failed and its committed trajectory meets the newest forecasts
#   replan_benchmark.hpp  foresight_planner_common, the problems every planner benchmark times
#                         (header only: the SDK and Google Benchmark)
add_subdirectory(spline)
add_subdirectory(evasion)

add_library(foresight_planner_common INTERFACE)
target_include_directories(foresight_planner_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_planner_common INTERFACE Foresight::sdk)
