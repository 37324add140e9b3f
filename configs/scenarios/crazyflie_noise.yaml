# The paper's sinusoid scenario under the localisation noise it measured on a Crazyflie in a
# motion-capture arena (section IV-D: per-axis bias and variance), with the POF told the measured
# variance as its R.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 60}
world:
  layout: {count: 5, motion: sinusoid, speed: 5.0, nominal_speed: 6.8, nominal_acceleration: 2.0}
sensing: {plugin: sim_mocap, rate: 100, noise: crazyflie}
predictors:
  pof: {plugin: kf_cv}
planners:
  no_avoidance: {plugin: direct, v_max: 10.0, a_max: 20.0}
outputs:
  log: {plugin: run_log}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: pof, planner: no_avoidance}
