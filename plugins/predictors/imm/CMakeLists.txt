# plugins/predictors/imm: interacting multiple model predictor (cv, ca, ct) on kf_cv's pieces.
add_library(foresight_imm_core STATIC
  motion_models.cpp mode_forecast.cpp mode_probabilities.cpp imm_options.cpp imm_filter.cpp imm_predictor.cpp)
set_target_properties(foresight_imm_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(foresight_imm_core
  PUBLIC Foresight::sdk foresight_predictor_common foresight_kf_cv_core
  PRIVATE foresight_warnings)

foresight_add_plugin(foresight_imm SOURCES plugin.cpp LIBS foresight_imm_core)

foresight_add_test(imm_test
  SOURCES motion_models_test.cpp mode_forecast_test.cpp mode_probabilities_test.cpp imm_filter_test.cpp
          imm_consistency_test.cpp imm_predictor_test.cpp
  LIBS foresight_imm_core Foresight::sdk_testing Boost::headers)

foresight_add_benchmark(imm_benchmark SOURCES imm_benchmark.cpp LIBS foresight_imm_core)

# The forecast RMSE table of docs/benchmarks.md: kf_cv against imm on the paper's four motions.
if(FORESIGHT_BUILD_BENCHMARKS AND TARGET foresight_world)
  add_executable(imm_forecast_accuracy imm_forecast_accuracy.cpp)
  target_link_libraries(imm_forecast_accuracy PRIVATE foresight_imm_core foresight_world Foresight::sdk_testing
                        foresight_warnings)
  set_target_properties(imm_forecast_accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
endif()
