add_subdirectory(kf_cv)
add_subdirectory(hold_last)
add_subdirectory(oracle)
