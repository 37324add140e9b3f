# Written by foresight's crazyswarm output: one Crazyflie per agent.
crazyflies:
- id: 1  # agent cf1
  channel: 80
  initialPosition: [-2.6, 0, 0.0]
  type: default
