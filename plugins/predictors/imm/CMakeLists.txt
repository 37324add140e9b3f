# plugins/predictors/imm: interacting multiple model predictor (cv, ca, ct). What it shares with
# kf_cv (the constant-velocity Gaussian, the covariance guard, R, the NIS gate and restart, the
# forecast grid and eq. 19's horizon) comes from plugins/predictors/common; tests/predictors holds
# its comparisons with kf_cv.
add_library(foresight_imm_core STATIC
  motion_models.cpp mode_forecast.cpp mode_probabilities.cpp imm_options.cpp imm_filter.cpp imm_predictor.cpp)
set_target_properties(foresight_imm_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_imm_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_imm_core
  PUBLIC Foresight::sdk foresight_predictor_common
  PRIVATE foresight_warnings)

foresight_add_plugin(foresight_imm SOURCES plugin.cpp LIBS foresight_imm_core)

foresight_add_test(imm_test
  SOURCES motion_models_test.cpp mode_forecast_test.cpp mode_probabilities_test.cpp imm_filter_test.cpp
          imm_consistency_test.cpp
  LIBS foresight_imm_core Foresight::sdk_testing Boost::headers)
# Its own executable: the conformance suite's threads check also runs under ThreadSanitizer.
foresight_add_test(imm_predictor_test SOURCES imm_predictor_test.cpp
  LIBS foresight_imm_core Foresight::sdk_testing THREAD_TESTS "ImmPredictor.Conforms")

foresight_add_benchmark(imm_benchmark SOURCES imm_benchmark.cpp LIBS foresight_imm_core)
