# The oracle needs the simulated world's truth; on replayed data it must refuse, clearly.
sensing: {plugin: replay, file: recorded.csv}
predictors:
  truth: {plugin: oracle}
planners:
  no_avoidance: {plugin: direct}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [10, 0, 1], predictor: truth, planner: no_avoidance}
