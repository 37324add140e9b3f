# plugins/sensing/replay: obstacle measurements from a recorded CSV file.
add_library(foresight_replay_core STATIC replay.cpp replay_file.cpp)
target_include_directories(foresight_replay_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_replay_core PUBLIC Foresight::sdk PRIVATE foresight_warnings)
set_target_properties(foresight_replay_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_replay SOURCES plugin.cpp LIBS foresight_replay_core)

foresight_add_test(replay_test SOURCES replay_test.cpp
  LIBS foresight_replay_core Foresight::sdk_testing)
