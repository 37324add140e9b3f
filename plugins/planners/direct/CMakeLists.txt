# plugins/planners/direct: the no-avoidance floor of every benchmark, a minimum-jerk flight to the
# goal within v_max and a_max.
add_library(foresight_direct_core STATIC direct_planner.cpp)
target_include_directories(foresight_direct_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_direct_core PUBLIC Foresight::sdk PRIVATE foresight_warnings)
set_target_properties(foresight_direct_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_direct SOURCES plugin.cpp LIBS foresight_direct_core)

# The conformance suite's threads check also runs under ThreadSanitizer.
foresight_add_test(direct_planner_test SOURCES direct_planner_test.cpp
  LIBS foresight_direct_core Foresight::sdk_testing
  THREAD_TESTS "DirectPlanner.ConformsToThePlannerContract")
foresight_add_benchmark(direct_planner_benchmark
  SOURCES direct_planner_benchmark.cpp
  LIBS foresight_direct_core)
