sensing: {plugin: sim_mocap}
world:
  layout: {count: 1, motion: straight, speed: 1.0}
predictors:
  pof: {plugin: kf_vc}
  hold: {plugin: hold_last, horizn: 2.0}
planners:
  no_avoidance: {plugin: direct}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: pof, planner: no_avoidance}
  - {name: uav1, start: [0, 2, 1], goal: [10, 2, 1], predictor: hold, planner: no_avoidance}
