# The base pipeline of sweep_bench.yaml: a 30 m route past 3 obstacles, flown by the `direct`
# planner so that each run costs milliseconds even under the sanitizers.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 20}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60}
world:
  layout: {count: 3, motion: straight, speed: 1.0, nominal_speed: 4.0, nominal_acceleration: 2.0}
sensing: {plugin: sim_mocap, rate: 50, noise: none}
predictors:
  hold: {plugin: hold_last}
  pof: {plugin: kf_cv}
planners:
  no_avoidance: {plugin: direct, v_max: 8.0, a_max: 10.0}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [30, 0, 1], predictor: hold, planner: no_avoidance}
