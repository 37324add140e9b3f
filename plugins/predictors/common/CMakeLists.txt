# plugins/predictors/common: what the built-in predictors share, one static library with its
# include root here (never plugins/predictors, which would put every predictor's folder on its
# users' path). Namespace foresight::predictors; it uses the SDK and Boost.Math only. The
# measurement screen, NIS gate, forecast grid and update counts every predictor needs are the
# SDK's (foresight/*.hpp), for third-party predictors too.
#   forecast_grid                                      the forecast grid's parameters (step,
#                                                      horizon, margin), declared once
#   cv_gaussian, cholesky3, covariance_guard           the constant-velocity Gaussian of kf_cv's
#                                                      POF and the IMM's cv mode, the 3x3 Cholesky
#                                                      and the covariance guard of both filters
#   filter_settings                                    the settings kf_cv and imm share: R, sigma_v0,
#                                                      the NIS gate and restart, eq. 19's horizon
#   forecast_limit                                     the check of a forecast's points against the
#                                                      run's limits.max_forecast_samples
#   dense_reference_kf                                 a test-only reference
add_library(foresight_predictor_common STATIC cv_gaussian.cpp covariance_guard.cpp filter_settings.cpp)
set_target_properties(foresight_predictor_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(foresight_predictor_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_predictor_common PUBLIC Foresight::sdk PRIVATE Boost::headers foresight_warnings)

foresight_add_test(predictor_common_test
  SOURCES cholesky3_test.cpp cv_gaussian_test.cpp covariance_guard_test.cpp filter_settings_test.cpp
  LIBS foresight_predictor_common Foresight::sdk_testing)
