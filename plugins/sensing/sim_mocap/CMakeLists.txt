# plugins/sensing/sim_mocap: simulated motion capture, the world's truth with noise.
add_library(foresight_sim_mocap_core STATIC sim_mocap.cpp seeded_random.cpp)
target_include_directories(foresight_sim_mocap_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_sim_mocap_core PUBLIC Foresight::sdk PRIVATE foresight_warnings)
set_target_properties(foresight_sim_mocap_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_sim_mocap SOURCES plugin.cpp LIBS foresight_sim_mocap_core)

foresight_add_test(sim_mocap_test
  SOURCES seeded_random_test.cpp sim_mocap_test.cpp
  LIBS foresight_sim_mocap_core Foresight::sdk_testing)
