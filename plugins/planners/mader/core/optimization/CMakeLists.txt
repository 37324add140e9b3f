# plugins/planners/mader/core/optimization: MADER's optimiser backends, fixed_planes (the convex
# problem with the guess's planes, a dense interior-point solver) and nlopt_joint (NLopt AUGLAG
# over control points and planes), on one model of the problem (spline_model.hpp).
# Depends on: problem (spline, separation), NLopt.
find_package(NLopt 2.7 REQUIRED)

add_library(foresight_mader_optimization STATIC
  spline_model.cpp convex_qcqp.cpp convex_qcqp_slsqp.cpp fixed_planes.cpp joint_problem.cpp
  nlopt_joint.cpp)
set_target_properties(foresight_mader_optimization PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_mader_optimization PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_mader_optimization
  PUBLIC Foresight::sdk foresight_mader_problem
  PRIVATE NLopt::nlopt foresight_warnings)

foresight_add_test(mader_optimization_test
  SOURCES spline_model_test.cpp convex_qcqp_test.cpp fixed_planes_test.cpp nlopt_joint_test.cpp
  LIBS foresight_mader_optimization)

foresight_add_benchmark(mader_optimization_benchmark
  SOURCES optimization_benchmark.cpp LIBS foresight_mader_optimization)
