# core/separation: separating planes between point sets (GJK), the obstacle and agent hulls
# per planning interval, and the boxes inside them (HullCores). Depends on: the planners' common
# spline library (the MINVO and Bernstein bases).
add_library(foresight_mader_separation STATIC separator.cpp interval_hulls.cpp hull_cores.cpp)
set_target_properties(foresight_mader_separation PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_mader_separation PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_mader_separation
  PUBLIC Foresight::sdk
  PRIVATE foresight_planner_spline foresight_warnings)

foresight_add_test(mader_separation_test
  SOURCES separator_test.cpp interval_hulls_test.cpp hull_cores_test.cpp
  LIBS foresight_mader_separation foresight_planner_spline)

# The separator compiled again with Eigen's allocation guard on (and NDEBUG off, since the guard
# is an eigen_assert), so the test can forbid heap allocation inside a call; the guard needs every
# Eigen user in the program built with it.
foresight_add_test(mader_separator_no_malloc_test
  SOURCES separator_no_malloc_test.cpp separator.cpp
  LIBS Foresight::sdk)
if(TARGET mader_separator_no_malloc_test)
  target_include_directories(mader_separator_no_malloc_test
    PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
  target_compile_definitions(mader_separator_no_malloc_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(mader_separator_no_malloc_test PRIVATE -UNDEBUG)
  # The tests' shared precompiled header is built with NDEBUG and without the guard.
  set_target_properties(mader_separator_no_malloc_test PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
endif()

foresight_add_benchmark(mader_separation_benchmark
  SOURCES separation_benchmark.cpp
  LIBS foresight_mader_separation)
