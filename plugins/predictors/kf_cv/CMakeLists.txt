# plugins/predictors/kf_cv: the paper's Probabilistic Obstacle Filter (constant-velocity KF). Its
# Gaussian kernels and the settings it shares with imm are in plugins/predictors/common.
add_library(foresight_kf_cv_core STATIC
  cv_update.cpp process_noise_adapter.cpp kf_cv_options.cpp kf_cv_filter.cpp kf_cv_predictor.cpp
  velocity_reversion.cpp)
set_target_properties(foresight_kf_cv_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_kf_cv_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_kf_cv_core
  PUBLIC Foresight::sdk foresight_predictor_common
  PRIVATE foresight_warnings)

foresight_add_plugin(foresight_kf_cv SOURCES plugin.cpp LIBS foresight_kf_cv_core)

foresight_add_test(kf_cv_test
  SOURCES cv_update_test.cpp kf_cv_filter_test.cpp kf_cv_consistency_test.cpp
          process_noise_adapter_test.cpp velocity_reversion_test.cpp
  LIBS foresight_kf_cv_core Foresight::sdk_testing Boost::headers)
# Its own executable: the conformance suite's threads check also runs under ThreadSanitizer.
foresight_add_test(kf_cv_predictor_test SOURCES kf_cv_predictor_test.cpp
  LIBS foresight_kf_cv_core Foresight::sdk_testing THREAD_TESTS "KfCvPredictor.Conforms")

foresight_add_benchmark(kf_cv_benchmark SOURCES kf_cv_benchmark.cpp LIBS foresight_kf_cv_core)
