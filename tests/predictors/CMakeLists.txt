# tests/predictors: predictors side by side. A plugin's own tests link no other plugin's core
# (the plugin_boundaries check), so the comparisons between two of them live here.
#   kf_cv_motion_test      kf_cv's forecast accuracy on the paper's four motions, hold_last as the
#                          baseline (the q table quoted by kf_cv's accel_noise_density)
#   imm_kf_cv_test         imm with one cv model is kf_cv step for step; on a turn imm errs less
#   imm_forecast_accuracy  a program, built with the benchmarks: the forecast RMSE table of
#                          docs/benchmarks.md ("IMM"), kf_cv against imm
foresight_add_test(imm_kf_cv_test SOURCES imm_kf_cv_test.cpp
                   LIBS foresight_imm_core foresight_kf_cv_core Foresight::sdk_testing)

if(TARGET foresight_world)
  foresight_add_test(kf_cv_motion_test
    SOURCES kf_cv_motion_test.cpp
    LIBS foresight_kf_cv_core foresight_hold_last_core foresight_world Foresight::sdk_testing)
endif()

if(FORESIGHT_BUILD_BENCHMARKS AND TARGET foresight_world)
  add_executable(imm_forecast_accuracy imm_forecast_accuracy.cpp)
  target_link_libraries(imm_forecast_accuracy PRIVATE foresight_imm_core foresight_kf_cv_core foresight_world
                        Foresight::sdk_testing foresight_warnings)
  set_target_properties(imm_forecast_accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
endif()
