# A live flight in the Crazyflie arena (docs/crazyswarm.md, "Stream: the live loop"): the obstacle
# drones fly the arena's simulated obstacles (the world below, as configs/arena_crazyflie.yaml
# has it), streamed by the crazyswarm output alongside the agent; their real positions come back
# from Crazyswarm's motion capture through bridge.py and udp_mocap; the POF forecasts them; MADER
# replans on the wall clock; the agent's committed trajectory, ended at the goal at rest by the
# final approach, is streamed to bridge.py, which flies every setpoint with cmdFullState.
#   1. a dry run, no bridge: foresight run examples/crazyswarm/live_flight.yaml --out out/live-dry
#      (no obstacle is seen, so the agent flies straight; it writes the swarm files and the start
#      positions of every Crazyflie, upload_plan.json)
#   2. bridge.py stream --agent-id 1 --obstacle-ids 2 3 --plan out/live-dry/crazyswarm/upload_plan.json
#   3. foresight run examples/crazyswarm/live_flight.yaml
seed: 1
clock: {mode: realtime, step: 0.01, max_duration: 30}
# The real compute time of each replan is charged; the planner must answer within 0.2 s. The flight
# ends at the goal at rest, within the Crazyflie limits the planner keeps.
planning:
  latency: measured
  budget: 0.2
  final_approach: {v_max: &v_max [1.0, 1.0, 1.0], a_max: &a_max [2.0, 2.0, 2.0], j_max: &j_max [5.0, 5.0, 5.0]}

# The obstacles the drones fly: two trefoil knots at 1.5 m/s across the route. Their ids are the
# obstacle drones' Crazyflie ids (2 and 3, right after the agent's), which the motion capture
# reports them by.
world:
  layout:
    count: 2
    first_id: 2
    motion: trefoil
    speed: 1.5
    size: [0.3, 0.3, 0.3]
    shape: {trefoil_scale: 0.3, vertical_amplitude: 0.8}
    first_fraction: 0.35
    last_fraction: 0.65
    jitter: 0.1
    nominal_speed: 0.8
    nominal_acceleration: 2.0
    max_heading_deviation: 0.2

sensing: {plugin: udp_mocap, host: 127.0.0.1, port: 50200, agent_ids: [1], max_age: 0.1}

predictors:
  pof: {plugin: kf_cv, initialisation: single_point, initial_velocity_sigma: 2.0, accel_noise_density: 1.0}

planners:
  mader:
    plugin: mader
    v_max: *v_max
    a_max: *a_max
    j_max: *j_max
    planning_radius: 3.0
    factor_alloc: 1.5
    time_budget: realtime
    workspace_min: [-3.115, -1.8, 0.0]
    workspace_max: [3.115, 1.8, 2.2]

outputs:
  crazyswarm:
    plugin: crazyswarm
    mode: both
    bridge_host: 127.0.0.1
    bridge_port: 50100
    arena_min: [-3.115, -1.8, 0.0]
    arena_max: [3.115, 1.8, 2.2]
    v_max: *v_max
    a_max: *a_max
    j_max: *j_max
  log: {plugin: run_log}

agents:
  - {name: cf1, start: [-2.6, 0, 1.1], goal: [2.6, 0, 1.1], radius: 0.05, perception_range: 3.0, replan_period: 0.1,
     grace_period: 0.5, predictor: pof, planner: mader}
