add_subdirectory(run_log)
