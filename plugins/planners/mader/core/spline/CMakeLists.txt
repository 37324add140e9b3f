# plugins/planners/mader/core/spline: clamped uniform cubic B-splines (per-segment matrices derived
# from the knots), the MINVO / Bezier / B-spline bases, and MADER's time allocation.
add_library(foresight_mader_spline STATIC
  bases.cpp clamped_bspline.cpp spline_basis.cpp time_allocation.cpp)
set_target_properties(foresight_mader_spline PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_mader_spline PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_mader_spline PUBLIC Foresight::sdk PRIVATE foresight_warnings)

foresight_add_test(mader_spline_test
  SOURCES bases_test.cpp clamped_bspline_test.cpp spline_basis_test.cpp time_allocation_test.cpp
  LIBS foresight_mader_spline)

foresight_add_benchmark(mader_spline_benchmark
  SOURCES spline_benchmark.cpp LIBS foresight_mader_spline)
