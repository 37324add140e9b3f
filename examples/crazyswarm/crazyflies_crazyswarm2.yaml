# Written by foresight's crazyswarm output: the agents' Crazyflies, then the obstacle drones'.
fileversion: 3
robots:
  cf1:  # agent cf1
    enabled: true
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [-2.6, 0, 0.0]
    type: cf21
  cf2:  # obstacle 1
    enabled: true
    uri: radio://0/80/2M/E7E7E7E702
    initial_position: [-0.8997290774042364, 0.014243483226367426, 0.0]
    type: cf21
  cf3:  # obstacle 2
    enabled: true
    uri: radio://0/80/2M/E7E7E7E703
    initial_position: [1.8485848745670952, 0.05249730335273983, 0.0]
    type: cf21
robot_types:
  cf21:
    motion_capture: {tracking: librigidbodytracker, marker: default_single_marker, dynamics: default}
    big_quad: false
    battery: {voltage_warning: 3.8, voltage_critical: 3.7}
all:
  firmware_logging: {enabled: true, default_topics: {pose: {frequency: 10}, status: {frequency: 1}}}
  firmware_params:
    commander: {enHighLevel: 1}
    stabilizer: {estimator: 2, controller: 2}
  reference_frame: world
  broadcasts: {num_repeats: 15, delay_between_repeats_ms: 1}
