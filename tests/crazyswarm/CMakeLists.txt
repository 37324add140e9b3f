# The live loop of a Crazyflie flight on loopback: fake mocap -> udp_mocap -> POF -> planner ->
# crazyswarm stream -> a receiver, with the realtime clock.
foresight_add_test(live_loop_test SOURCES live_loop_test.cpp LIBS foresight_runtime Boost::headers Threads::Threads)
add_dependencies(live_loop_test foresight_udp_mocap foresight_crazyswarm foresight_kf_cv foresight_direct)

# The datagram formats of examples/crazyswarm/bridge.py against the C++ encoders and decoder.
foresight_add_test(bridge_formats_test SOURCES bridge_formats_test.cpp
                   LIBS foresight_crazyswarm_core foresight_udp_mocap_core)
