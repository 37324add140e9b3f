# plugins/predictors: the built-in obstacle predictors. `common` holds what they share (the
# forecast grid, the measurement screen, outcome counts; the Gaussian kernels and the settings of
# kf_cv and imm); it uses the SDK only. No predictor links or includes another's folder.
add_subdirectory(common)
add_subdirectory(kf_cv)
add_subdirectory(hold_last)
add_subdirectory(oracle)
add_subdirectory(imm)
