# A short version of the default scenario (30 m route, 3 obstacles) for fast end-to-end tests.
seed: 3
clock: {mode: sim, step: 0.01, max_duration: 30}
planning: {latency: fixed, fixed_latency: 0.05, budget: 0.5}
world:
  layout: {count: 3, motion: sinusoid, speed: 3.0, nominal_speed: 4.0, nominal_acceleration: 2.0}
sensing: {plugin: sim_mocap, rate: 50, noise: isotropic, sigma: 0.2}
predictors:
  pof: {plugin: kf_cv}
planners:
  no_avoidance: {plugin: direct, v_max: 8.0, a_max: 10.0}
outputs:
  log: {plugin: run_log}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [30, 0, 1], predictor: pof, planner: no_avoidance}
