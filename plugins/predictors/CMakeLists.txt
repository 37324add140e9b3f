# plugins/predictors: the built-in obstacle predictors. `common` holds the few pieces the three
# share (the forecast grid, the measurement screen, outcome counts); it uses the SDK only.
add_subdirectory(common)
add_subdirectory(kf_cv)
add_subdirectory(hold_last)
add_subdirectory(oracle)
add_subdirectory(imm)
