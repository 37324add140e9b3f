# plugins/predictors/common: header-only helpers shared by the built-in predictors (SDK only): the
# forecast grid's parameters. The measurement screen, NIS gate, forecast grid and update counts are
# the SDK's (foresight/*.hpp), for third-party predictors too.
add_library(foresight_predictor_common INTERFACE)
target_include_directories(foresight_predictor_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(foresight_predictor_common INTERFACE Foresight::sdk)
