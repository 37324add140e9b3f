# framework/world: the simulated world's obstacles (the paper's four motions, sampled and
# expression paths with drawn parameters), the paper's crossing layout, swarm formations and
# forests, and the seeded draws they share. Depends on: sdk, muparser.
add_library(foresight_world STATIC
  seeded_stream.cpp draw.cpp analytic_motions.cpp natural_cubic_spline.cpp samples_motion.cpp
  expression_motion.cpp path_motion.cpp motion.cpp layout.cpp formation.cpp forest.cpp world.cpp)
target_include_directories(foresight_world PUBLIC "${PROJECT_SOURCE_DIR}/framework")
target_link_libraries(foresight_world PUBLIC Foresight::sdk PRIVATE muparser::muparser
                      foresight_warnings)

foresight_add_test(world_test
  SOURCES draw_test.cpp analytic_motions_test.cpp natural_cubic_spline_test.cpp
          samples_motion_test.cpp expression_motion_test.cpp path_motion_test.cpp layout_test.cpp
          formation_test.cpp forest_test.cpp world_test.cpp
  LIBS foresight_world)
