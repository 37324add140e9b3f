# plugins/predictors/common: header-only helpers shared by the built-in predictors (SDK only).
add_library(foresight_predictor_common INTERFACE)
target_include_directories(foresight_predictor_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_predictor_common INTERFACE Foresight::sdk)

# The SDK's predictor conformance check, run against deliberately broken predictors.
foresight_add_test(predictor_conformance_test SOURCES predictor_conformance_test.cpp
                   LIBS foresight_predictor_common Foresight::sdk_testing)
