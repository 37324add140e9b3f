# Issue 15, point 1: a run of 1e7 s in steps of 0.01 s has 10^9 steps, more than limits.max_steps
# (10^7); a max_duration of 1e17 overflowed the run loop's step count and "failed after 0.00 s".
clock: {mode: sim, step: 0.01, max_duration: 1e7}
world:
  layout: {count: 3, motion: sinusoid, speed: 3.0}
sensing: {plugin: sim_mocap, rate: 50}
predictors:
  pof: {plugin: kf_cv}
planners:
  no_avoidance: {plugin: direct}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [30, 0, 1], predictor: pof, planner: no_avoidance}
