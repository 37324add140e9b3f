# Every built-in plugin's parameter ranges: finite, and both ends of each run (issue 15).
foresight_add_test(parameter_ranges_test SOURCES parameter_ranges_test.cpp
                   LIBS foresight_runtime Boost::filesystem)
add_dependencies(parameter_ranges_test foresight_kf_cv foresight_imm foresight_hold_last
                 foresight_oracle foresight_direct foresight_mader foresight_ego foresight_sim_mocap
                 foresight_replay foresight_udp_mocap foresight_run_log foresight_crazyswarm)
