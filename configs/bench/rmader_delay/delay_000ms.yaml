# The RMADER paper's delay benchmark at an introduced delay of 0 ms (configs/bench/rmader_delay.yaml):
# 10 agents (0.15 m spheres) on a 10 m circle at 1 m height swap to their antipodal points; no
# obstacles. Every message between agents is delayed by 0 ms; RMADER's delay check is
# delta_DC = delay + 75 ms = 75 ms, as in the paper. The limits are the MADER circle swap's of
# tests/scenarios (v 2.5, a 30/30/9.6, j 30). Generated alike for each delay; only the delay and
# delta_DC differ.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 40}
# Fixed latency and a plan() budget that never binds: results do not depend on the machine.
# Staggered replans: agent i first replans at i/10 of its period, as unsynchronised agents do.
planning: {latency: fixed, fixed_latency: 0.05, budget: 60, replan_phase: staggered}
# No floor, as the RMADER paper's open space: the referee's default floor at z = 0 would fail
# most of these runs (agents dodge each other below 0.15 m; docs/benchmarks.md, "The floor").
world: {obstacles: [], bounds: {floor: none}}
sensing: {plugin: sim_mocap, noise: none}
predictors:
  none: {plugin: hold_last}
comm: {delay: 0.000}
planners:
  mader: {plugin: mader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30]}
  rmader: {plugin: rmader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30], delay_check: 0.075}
  ego: {plugin: ego, max_vel: 2.5, max_acc: 9.6}
agents:
  - {name: uav0, start: [10.0000, 0.0000, 1.0], goal: [-10.0000, 0.0000, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav1, start: [8.0902, 5.8779, 1.0], goal: [-8.0902, -5.8779, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav2, start: [3.0902, 9.5106, 1.0], goal: [-3.0902, -9.5106, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav3, start: [-3.0902, 9.5106, 1.0], goal: [3.0902, -9.5106, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav4, start: [-8.0902, 5.8779, 1.0], goal: [8.0902, -5.8779, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav5, start: [-10.0000, 0.0000, 1.0], goal: [10.0000, 0.0000, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav6, start: [-8.0902, -5.8779, 1.0], goal: [8.0902, 5.8779, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav7, start: [-3.0902, -9.5106, 1.0], goal: [3.0902, 9.5106, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav8, start: [3.0902, -9.5106, 1.0], goal: [-3.0902, 9.5106, 1.0], radius: 0.15, predictor: none, planner: mader}
  - {name: uav9, start: [8.0902, -5.8779, 1.0], goal: [-8.0902, 5.8779, 1.0], radius: 0.15, predictor: none, planner: mader}
