# Recorded measurements of one obstacle crossing the route, replayed without a world.
clock: {mode: sim, step: 0.01, max_duration: 20}
sensing: {plugin: replay, file: recorded.csv, variance: [0.01, 0.01, 0.01]}
predictors:
  pof: {plugin: kf_cv}
planners:
  no_avoidance: {plugin: direct, v_max: 4.0, a_max: 4.0}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: pof, planner: no_avoidance}
