# Obstacle paths added without compiling anything: one from a file of sampled truth (interpolated
# by a C2 cubic spline), one as a formula of t per axis (muparser), beside one of the paper's
# motions. See docs/world.md for the formats.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 30}
world:
  obstacles:
    - {id: 1, motion: samples, file: data/circling_obstacle.csv}
    - {id: 2, motion: expression, x: "20 + 2*cos(0.8*t)", y: "2*sin(0.8*t)", z: "1 + 0.5*sin(1.6*t)"}
    - {id: 3, motion: straight, speed: 2.0, anchor: [45, 0, 1], anchor_time: 6.0, heading: [-1, 0.2, 0]}
sensing: {plugin: sim_mocap, rate: 100, noise: isotropic, sigma: 0.1}
predictors:
  pof: {plugin: kf_cv}
planners:
  no_avoidance: {plugin: direct, v_max: 10.0, a_max: 20.0}
outputs:
  log: {plugin: run_log}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [60, 0, 1], predictor: pof, planner: no_avoidance}
