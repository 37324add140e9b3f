# A live flight in the Crazyflie arena (docs/crazyswarm.md, "Stream: the live loop"): the obstacle
# drones' positions come from Crazyswarm's motion capture through bridge.py and udp_mocap; the
# POF forecasts them; MADER replans on the wall clock; the crazyswarm output streams the committed
# trajectory's full-state setpoints to bridge.py, which flies them with cmdFullState. Start
# bridge.py first (it takes off and goes to the start), then
#   foresight run examples/crazyswarm/live_flight.yaml
# Without a bridge the run still works: no obstacle is seen, and the stream goes nowhere.
seed: 1
clock: {mode: realtime, step: 0.01, max_duration: 30}
# The real compute time of each replan is charged; the planner must answer within 0.2 s.
planning: {latency: measured, budget: 0.2}

sensing: {plugin: udp_mocap, host: 127.0.0.1, port: 50200, agent_ids: [1], max_age: 0.1}

predictors:
  pof: {plugin: kf_cv, initialisation: single_point, initial_velocity_sigma: 2.0, accel_noise_density: 1.0}

planners:
  mader:
    plugin: mader
    v_max: [1.0, 1.0, 1.0]
    a_max: [2.0, 2.0, 2.0]
    j_max: [5.0, 5.0, 5.0]
    planning_radius: 3.0
    factor_alloc: 1.5
    time_budget: realtime

outputs:
  crazyswarm:
    plugin: crazyswarm
    mode: both
    bridge_host: 127.0.0.1
    bridge_port: 50100
    arena_min: [-3.115, -1.8, 0.0]
    arena_max: [3.115, 1.8, 2.2]
  log: {plugin: run_log}

agents:
  - {name: cf1, start: [-2.6, 0, 1.1], goal: [2.6, 0, 1.1], radius: 0.05, perception_range: 3.0, replan_period: 0.1,
     grace_period: 0.5, predictor: pof, planner: mader}
