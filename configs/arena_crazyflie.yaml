# The paper's real-world setup (section V-E) in simulation: one Crazyflie crosses a 6.23 m x 3.6 m
# x 2.2 m motion-capture arena (centred on x and y, floor at z = 0) while two obstacle drones cross
# its route. The obstacles are 0.15 m drones inflated to 0.3 m boxes, as in the paper, on the four
# motions at 0.5, 1.0 or 1.5 m/s (configs/bench/arena_crazyflie.yaml sweeps them; alone, this file
# flies the trefoil at 1.5 m/s). Sensing has the localisation noise the paper measured on a
# Crazyflie (section IV-D). The agent flies with Crazyflie limits; the planner keeps its plans in
# the arena (workspace_min/max) and the `crazyswarm` output still refuses a flight that leaves it,
# as an independent check, and writes the upload CSVs of the agent and the obstacle drones, the
# upload plan with the run's verdict and the swarm files to out/arena_crazyflie/seed-1/crazyswarm/.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 40}
# As in the paper_crossing benches: fixed charged latency, a wall-clock budget that never binds.
# A flight to be flown ends at its goal at rest: once the agent passes its goal test (0.15 m),
# the host appends a final approach within the Crazyflie limits below, checked against the
# forecasts, and the run goes on until the agent rests at the goal.
planning:
  latency: fixed
  fixed_latency: 0.05
  budget: 60
  final_approach: {v_max: &v_max [1.0, 1.0, 1.0], a_max: &a_max [2.0, 2.0, 2.0], j_max: &j_max [5.0, 5.0, 5.0]}

world:
  layout:
    count: 2
    # Each motion of the bench's sweep takes its own keys from this shape, sized to the arena: a
    # trefoil knot of 1.65 x 1.53 x 0.6 m; a vertical wave of amplitude 0.8 m about the route's
    # 1.1 m height (0.3 to 1.9 m; the world's default 1.5 m would leave the arena); the sinusoid
    # keeps the default amplitude 1 m (0.1 to 2.1 m).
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
  # The straight line flies exactly along the agent's route, head-on: an agent that does not
  # dodge is hit in every run. straight_offset is the same line moved sideways, square to the
  # route, by an offset drawn for every obstacle of every seed (configs/bench/arena_crazyflie.yaml
  # keeps the head-on line as its own cell).
  motions:
    straight_offset: {motion: straight, lateral_offset: {uniform: [-0.5, 0.5]}}
  # The referee's bounds: the arena's walls, floor and ceiling (a flight that leaves them fails).
  bounds: {min: [-3.115, -1.8, 0.0], max: [3.115, 1.8, 2.2]}

sensing: {plugin: sim_mocap, rate: 100, noise: crazyflie}

predictors:
  hold: {plugin: hold_last}                                 # MADER: the obstacle stays where it was last seen
  # POF+MADER. The arena's obstacles move at 1.5 m/s at most: sigma_v0 2 m/s covers them (the
  # default 10 m/s is for the 10 m/s benches and makes young tracks' forecasts metres wide here),
  # and q 1 suits these slow motions (as pof_adaptive's floor in scenarios/paper_crossing.yaml).
  pof: {plugin: kf_cv, initialisation: single_point, initial_velocity_sigma: 2.0, accel_noise_density: 1.0}

planners:
  # Crazyflie 2.1 limits (conservative indoor values) and a planning radius the size of the
  # perception range, which is the arena's half length.
  mader:
    plugin: mader
    v_max: *v_max
    a_max: *a_max
    j_max: *j_max
    planning_radius: 3.0
    factor_alloc: 1.5
    # The arena box: every plan keeps the agent's sphere inside it (the crazyswarm output's
    # arena check below stays as the independent referee).
    workspace_min: [-3.115, -1.8, 0.0]
    workspace_max: [3.115, 1.8, 2.2]

outputs:
  # The arena's walls, floor and ceiling: a flight whose sphere leaves them is refused (the run
  # fails, and a bench counts it as an error). The obstacle drones fly the world's obstacles where
  # they are inside the arena; the verdict in upload_plan.json checks the flight against the same
  # limits.
  crazyswarm:
    plugin: crazyswarm
    mode: upload                # a flight planned beforehand; examples/crazyswarm/live_flight.yaml streams
    arena_min: [-3.115, -1.8, 0.0]
    arena_max: [3.115, 1.8, 2.2]
    v_max: *v_max
    a_max: *a_max
    j_max: *j_max
  # The obstacles' true paths, the agent's flight and the forecasts' ends, every 50 ms.
  log: {plugin: run_log, truth_every: 5, forecast_points: ends}

agents:
  - {name: cf1, start: [-2.6, 0, 1.1], goal: [2.6, 0, 1.1], radius: 0.05, perception_range: 3.0, replan_period: 0.1,
     predictor: pof, planner: mader}
