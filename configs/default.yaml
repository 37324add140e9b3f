# The main job until the MADER planner lands (issue 3): the paper's simulated sinusoid scenario
# (section V-C: start and goal 90 m apart, 5 obstacles at 5 m/s crossing the route, perception
# range 10 m, sensor noise sigma 0.2 m), flown by the no-avoidance `direct` planner while the POF
# (`kf_cv`) forecasts every obstacle it perceives. `foresight run configs/default.yaml` prints the
# run's metrics and the forecast accuracy, and writes the run log to out/default/seed-1/.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 60}
planning: {latency: fixed, fixed_latency: 0.05, budget: 0.5}

world:
  layout:
    count: 5
    motion: sinusoid
    speed: 5.0
    size: [0.3, 0.3, 0.3]
    # The direct planner (replanning at 10 Hz, each replan the fastest minimum-jerk flight within
    # its limits) averages about 6.8 m/s over the 90 m.
    nominal_speed: 6.8
    nominal_acceleration: 2.0

sensing: {plugin: sim_mocap, rate: 100, noise: isotropic, sigma: 0.2}

predictors:
  pof: {plugin: kf_cv}

planners:
  no_avoidance: {plugin: direct, v_max: 10.0, a_max: 20.0}

outputs:
  log: {plugin: run_log}

agents:
  - name: uav0
    start: [0, 0, 1]
    goal: [90, 0, 1]
    radius: 0.15
    perception_range: 10.0
    replan_period: 0.1
    predictor: pof
    planner: no_avoidance
