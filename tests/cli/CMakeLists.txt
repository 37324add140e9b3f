# The `foresight` program run as a user runs it.
foresight_add_test(cli_test SOURCES cli_test.cpp LIBS)
target_compile_definitions(cli_test PRIVATE FORESIGHT_PROGRAM="$<TARGET_FILE:foresight>")
add_dependencies(cli_test foresight foresight_mader foresight_kf_cv foresight_hold_last foresight_oracle foresight_direct
                 foresight_sim_mocap foresight_replay foresight_run_log)
