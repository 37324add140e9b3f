# core/problem: SplineProblem, the replan as the search and the optimisers see it (header only).
# Depends on: the planners' common spline library, separation.
add_library(foresight_mader_problem INTERFACE)
target_include_directories(foresight_mader_problem INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_mader_problem INTERFACE foresight_planner_spline foresight_mader_separation)
