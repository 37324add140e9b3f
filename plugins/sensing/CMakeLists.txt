add_subdirectory(sim_mocap)
add_subdirectory(replay)
