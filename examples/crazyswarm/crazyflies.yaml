# Written by foresight's crazyswarm output: the agents' Crazyflies, then the obstacle drones'.
crazyflies:
- id: 1  # agent cf1
  channel: 80
  initialPosition: [-2.6, 0, 0.0]
  type: default
- id: 2  # obstacle 1
  channel: 80
  initialPosition: [-0.8997290774042364, 0.014243483226367426, 0.0]
  type: default
- id: 3  # obstacle 2
  channel: 80
  initialPosition: [1.8485848745670952, 0.05249730335273983, 0.0]
  type: default
