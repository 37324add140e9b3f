add_subdirectory(sim_mocap)
add_subdirectory(replay)
add_subdirectory(udp_mocap)
