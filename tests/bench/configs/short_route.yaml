# The bench machinery tests' pipeline: configs/scenarios/paper_crossing.yaml's MADER and
# predictors on a 30 m route past 3 obstacles, a third of the paper route's cost per run.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 15}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60}
world:
  layout: {count: 3, motion: sinusoid, speed: 5.0, size: [0.3, 0.3, 0.3], nominal_speed: 8.0, nominal_acceleration: 20.0}
sensing: {plugin: sim_mocap, rate: 100, noise: none}
predictors:
  hold: {plugin: hold_last}
  pof: {plugin: kf_cv, initialisation: single_point}
planners:
  mader: {plugin: mader, v_max: [10, 10, 10], a_max: [20, 20, 20], j_max: [30, 30, 30], planning_radius: 10.0, factor_alloc: 1.5}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [30, 0, 1], radius: 0.15, perception_range: 10.0, replan_period: 0.1,
     predictor: hold, planner: mader}
