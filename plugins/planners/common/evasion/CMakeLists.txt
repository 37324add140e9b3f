# plugins/planners/common/evasion: the evasive flight to rest a planner flies instead of a
# committed trajectory that the newest forecasts say collides (evasion.hpp). Depends on the SDK
# alone (minimum-jerk flights, kinematic limits); namespace foresight::planners. Its include root
# is plugins/planners/common (headers are included as "evasion/...").
add_library(foresight_planner_evasion STATIC evasion.cpp)
set_target_properties(foresight_planner_evasion PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_planner_evasion PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_planner_evasion PUBLIC Foresight::sdk PRIVATE foresight_warnings)

foresight_add_test(planner_evasion_test SOURCES evasion_test.cpp LIBS foresight_planner_evasion)
