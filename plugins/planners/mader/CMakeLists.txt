# plugins/planners/mader: MADER and RMADER in one plugin library (plugins `mader` and `rmader`).
#   core/separation    separating planes between point sets, obstacle and agent hulls per interval
#   core/problem       SplineProblem: one replan as the search and the optimisers see it (header)
#   core/search        the "octopus" initial-guess search
#   core/optimization  the optimiser backends (fixed_planes, nlopt_joint)
#   core/replan        one replan from the host's problem to a candidate; the parameter schema
# Each core folder is a static library depending only on the folders above it, the SDK and the
# planners' common B-spline library (plugins/planners/common/spline: clamped uniform cubic
# B-splines, MINVO/Bezier/B-spline bases, time allocation); the planner classes (this folder)
# depend on all of them.
add_subdirectory(core/separation)
add_subdirectory(core/problem)
add_subdirectory(core/search)
add_subdirectory(core/optimization)
add_subdirectory(core/replan)

add_library(foresight_mader_core STATIC mader_planner.cpp rmader_planner.cpp)
target_include_directories(foresight_mader_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_mader_core PUBLIC foresight_mader_replan PRIVATE foresight_warnings)
set_target_properties(foresight_mader_core PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
foresight_add_plugin(foresight_mader SOURCES plugin.cpp LIBS foresight_mader_core)
# The conformance suite's threads checks also run under ThreadSanitizer.
foresight_add_test(rmader_planner_test SOURCES rmader_planner_test.cpp
  LIBS foresight_mader_core Foresight::sdk_testing
  THREAD_TESTS "MaderPlanner.ConformsToThePlannerContract:RmaderPlanner.ConformsToThePlannerContract")

foresight_add_benchmark(mader_benchmark SOURCES mader_benchmark.cpp LIBS foresight_mader_replan foresight_planner_common)
