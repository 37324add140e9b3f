# plugins/planners/common/spline: clamped uniform cubic B-splines (per-segment matrices derived
# from the knots), the MINVO / Bezier / B-spline bases, and MADER's time allocation (the
# time-optimal double integrator). Shared by mader, rmader and ego; namespace foresight::planners.
# Its include root is plugins/planners/common (headers are included as "spline/...").
add_library(foresight_planner_spline STATIC
  bases.cpp clamped_bspline.cpp spline_basis.cpp time_allocation.cpp)
set_target_properties(foresight_planner_spline PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_planner_spline PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_planner_spline PUBLIC Foresight::sdk PRIVATE foresight_warnings)

foresight_add_test(planner_spline_test
  SOURCES bases_test.cpp clamped_bspline_test.cpp spline_basis_test.cpp time_allocation_test.cpp
  LIBS foresight_planner_spline)

foresight_add_benchmark(planner_spline_benchmark
  SOURCES spline_benchmark.cpp LIBS foresight_planner_spline)
