# The `foresight` program run as a user runs it.
foresight_add_test(cli_test SOURCES cli_test.cpp LIBS)
target_compile_definitions(cli_test PRIVATE FORESIGHT_PROGRAM="$<TARGET_FILE:foresight>"
                           FORESIGHT_PIPELINE_FIXTURES="${PROJECT_BINARY_DIR}/tests/pipeline_fixtures"
                           FORESIGHT_LOADER_FIXTURES="${PROJECT_BINARY_DIR}/tests/loader_fixtures")
add_dependencies(cli_test foresight foresight_mader foresight_kf_cv foresight_hold_last foresight_oracle
                 foresight_direct foresight_sim_mocap foresight_replay foresight_run_log
                 misbehaving_planners failing_plugins aborting_initialiser segfaulting_initialiser)
