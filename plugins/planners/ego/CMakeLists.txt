# plugins/planners/ego: the EGO-style planner.
#   core/   options, clearance geometry, the B-spline cost terms, the L-BFGS solve (Ceres), the
#           bodies of a replan and the replanner; one static library with its tests beside it.
# The B-spline maths is the planners' common library (plugins/planners/common/spline), shared
# with mader rather than repeated, and so is the evasion after a failed replan (common/evasion).
find_package(Ceres 2.1 REQUIRED QUIET)

add_library(foresight_ego_core STATIC
  core/clearance.cpp core/ego_options.cpp core/ego_replanner.cpp core/initial_guess.cpp core/lbfgs_solver.cpp
  core/grid_astar.cpp core/rebound.cpp core/spline_cost.cpp
  core/surroundings.cpp ego_planner.cpp)
target_include_directories(foresight_ego_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/core")
target_link_libraries(foresight_ego_core PUBLIC Foresight::sdk foresight_planner_spline foresight_planner_evasion PRIVATE Ceres::ceres foresight_warnings)
set_target_properties(foresight_ego_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_ego SOURCES plugin.cpp LIBS foresight_ego_core)

foresight_add_test(ego_core_test
  SOURCES core/clearance_test.cpp core/grid_astar_test.cpp core/initial_guess_test.cpp core/lbfgs_solver_test.cpp core/rebound_test.cpp core/spline_cost_test.cpp core/ego_replanner_test.cpp core/ego_options_test.cpp
  LIBS foresight_ego_core Foresight::sdk_testing)
# Its own executable: the conformance suite's threads check also runs under ThreadSanitizer.
foresight_add_test(ego_planner_test SOURCES ego_planner_test.cpp
  LIBS foresight_ego_core Foresight::sdk_testing
  THREAD_TESTS "EgoPlanner.ConformsToThePlannerContract")
foresight_add_benchmark(ego_benchmark SOURCES ego_benchmark.cpp LIBS foresight_ego_core foresight_planner_common)
# Ceres brings glog and gflags, whose static initialisers allocate a flag registry that is never
# freed: once dlclose unmapped them, LeakSanitizer reported that registry as leaked by every test
# that scans the plugin directory. The plugin stays loaded for the life of the process instead.
target_link_options(foresight_ego PRIVATE -Wl,-z,nodelete)
