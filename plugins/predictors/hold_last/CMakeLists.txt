# plugins/predictors/hold_last: the obstacle stays where it was last measured (the paper's baseline).
add_library(foresight_hold_last_core STATIC hold_last.cpp)
set_target_properties(foresight_hold_last_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_hold_last_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_hold_last_core
  PUBLIC Foresight::sdk foresight_predictor_common
  PRIVATE foresight_warnings)

foresight_add_plugin(foresight_hold_last SOURCES plugin.cpp LIBS foresight_hold_last_core)

# The conformance suite's threads check also runs under ThreadSanitizer.
foresight_add_test(hold_last_test SOURCES hold_last_test.cpp
                   LIBS foresight_hold_last_core Foresight::sdk_testing
                   THREAD_TESTS "HoldLast.Conforms")
