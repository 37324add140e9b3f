# plugins/sensing/udp_mocap: live obstacle positions over UDP from the Crazyswarm bridge
# (examples/crazyswarm/bridge.py), for flights with the realtime clock.
add_library(foresight_udp_mocap_core STATIC udp_mocap.cpp mocap_packet.cpp)
target_include_directories(foresight_udp_mocap_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_udp_mocap_core PUBLIC Foresight::sdk Boost::headers Threads::Threads
                      PRIVATE fmt::fmt foresight_warnings)
set_target_properties(foresight_udp_mocap_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_udp_mocap SOURCES plugin.cpp LIBS foresight_udp_mocap_core)

foresight_add_test(udp_mocap_test SOURCES udp_mocap_test.cpp
  LIBS foresight_udp_mocap_core Foresight::sdk_testing)
