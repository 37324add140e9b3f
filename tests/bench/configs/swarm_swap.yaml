# The multi-agent fixture of the thread-count test (tests/bench): 4 agents on a 4 m circle swap
# to their antipodal points past 3 obstacles crossing the middle, with the POF, staggered replans
# and a comm delay, logged by run_log. Small enough for the ThreadSanitizer pass of
# scripts/test.sh; configs/bench/swarm_scale.yaml flies MADER's setting with up to 32 agents.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 12}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60, replan_phase: staggered}
world:
  obstacles:
    - {id: 1, motion: straight, speed: 1.0, anchor: [0, 0, 1], anchor_time: 2.0, heading: [1, 1, 0]}
    - {id: 2, motion: straight, speed: 1.0, anchor: [0, 0, 1.3], anchor_time: 3.0, heading: [-1, 0.5, 0]}
    - {id: 3, motion: straight, speed: 0.8, anchor: [0.5, -0.5, 0.8], anchor_time: 4.0, heading: [0, 1, 0]}
sensing: {plugin: sim_mocap, rate: 100, noise: isotropic, sigma: 0.05}
predictors:
  pof: {plugin: kf_cv}
comm: {delay: 0.02}
planners:
  mader: {plugin: mader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30]}
  rmader: {plugin: rmader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30], delay_check: 0.1}
outputs:
  log: {plugin: run_log}
agents:
  - {name: uav0, start: [4, 0, 1], goal: [-4, 0, 1], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav1, start: [0, 4, 1], goal: [0, -4, 1], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav2, start: [-4, 0, 1], goal: [4, 0, 1], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav3, start: [0, -4, 1], goal: [0, 4, 1], radius: 0.15, predictor: pof, planner: mader}
