# The live loop of a Crazyflie flight on loopback: fake mocap -> udp_mocap -> POF -> planner ->
# crazyswarm stream -> a receiver, with the realtime clock; one agent, then eight on two planning
# threads keeping their replan periods and a stream without gaps on the wall clock.
foresight_add_test(live_loop_test WALL_CLOCK SOURCES live_loop_test.cpp
  LIBS foresight_runtime Boost::headers Threads::Threads)
add_dependencies(live_loop_test foresight_udp_mocap foresight_crazyswarm foresight_kf_cv foresight_direct
                 foresight_mader)

# The datagram formats of examples/crazyswarm/bridge.py against the C++ encoders and decoder.
foresight_add_test(bridge_formats_test SOURCES bridge_formats_test.cpp
                   LIBS foresight_crazyswarm_core foresight_udp_mocap_core)

# The arena's flights as exported, over its seeds: at the goal at rest, the obstacle drones on the
# world's truth, late and early starts through the firmware mirror, no plan left by a refused run,
# the bridge flying the obstacle drones in step (on the fake pycrazyswarm).
foresight_add_test(arena_flight_test SOURCES arena_flight_test.cpp
                   LIBS foresight_runtime foresight_crazyswarm_core)
add_dependencies(arena_flight_test foresight_crazyswarm foresight_kf_cv foresight_hold_last
                 foresight_mader foresight_sim_mocap foresight_run_log)

# bridge.py against the fake pycrazyswarm: verdicts, forced flights, the stream in the simulator,
# the start check.
foresight_add_test(bridge_test SOURCES bridge_test.cpp
                   LIBS foresight_crazyswarm_core Boost::headers Threads::Threads fmt::fmt)
