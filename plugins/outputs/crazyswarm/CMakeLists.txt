# plugins/outputs/crazyswarm: the flown trajectory as Crazyswarm uploads it (uav_trajectory CSVs,
# raw firmware pieces, an upload plan with the run's verdict) and streams it (full-state setpoints
# over UDP to examples/crazyswarm/bridge.py), the obstacle drones' flights, and the swarm files.
add_library(foresight_crazyswarm_core STATIC
  upload_pieces.cpp upload_plan.cpp uav_trajectory_csv.cpp raw_piece_packer.cpp full_state_setpoint.cpp
  setpoint_packet.cpp udp_sender.cpp swarm_files.cpp obstacle_flight.cpp flight_verdict.cpp
  staged_directory.cpp crazyswarm_output.cpp)
target_include_directories(foresight_crazyswarm_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(foresight_crazyswarm_core
  PUBLIC Foresight::sdk Boost::headers Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt foresight_warnings)
set_target_properties(foresight_crazyswarm_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foresight_add_plugin(foresight_crazyswarm SOURCES plugin.cpp LIBS foresight_crazyswarm_core)

foresight_add_test(crazyswarm_test
  SOURCES upload_test.cpp raw_piece_packer_test.cpp full_state_setpoint_test.cpp udp_stream_test.cpp
          crazyswarm_output_test.cpp handover_test.cpp obstacle_flight_test.cpp
  LIBS foresight_crazyswarm_core fmt::fmt Foresight::sdk_testing)
