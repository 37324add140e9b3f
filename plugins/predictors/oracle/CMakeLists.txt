# plugins/predictors/oracle: the true future from the simulated world (the benchmark's ceiling).
add_library(foresight_oracle_core STATIC oracle.cpp)
set_target_properties(foresight_oracle_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_oracle_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_oracle_core
  PUBLIC Foresight::sdk foresight_predictor_common
  PRIVATE foresight_warnings)

foresight_add_plugin(foresight_oracle SOURCES plugin.cpp LIBS foresight_oracle_core)

foresight_add_test(oracle_test SOURCES oracle_test.cpp
                   LIBS foresight_oracle_core Foresight::sdk_testing)
