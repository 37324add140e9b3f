add_subdirectory(run_log)
add_subdirectory(crazyswarm)
