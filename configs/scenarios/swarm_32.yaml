# 32 agents on a 20 m circle swap to their antipodal points through four obstacles circling the
# centre, for at most 60 s of simulated time: the run docs/viewer.md measures the replay page on
# (its size and load time). MADER at v 0.7 m/s takes longer than the 60 s to get everyone across,
# so the log holds the whole minute. The agent list is generated: agent i starts at angle
# 2 pi i / 32 and heights alternate between 1 and 1.6 m.
#   foresight run configs/scenarios/swarm_32.yaml --out out/swarm_32
#   foresight view out/swarm_32
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 60}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60, replan_phase: staggered}
world:
  obstacles:
    - {id: 1, motion: expression, size: [0.4, 0.4, 0.4], x: "7*cos(0.25*t + 0.0000)", y: "7*sin(0.25*t + 0.0000)", z: "1.3 + 0.3*sin(0.5*t + 0.0000)"}
    - {id: 2, motion: expression, size: [0.4, 0.4, 0.4], x: "7*cos(0.25*t + 1.5708)", y: "7*sin(0.25*t + 1.5708)", z: "1.3 + 0.3*sin(0.5*t + 1.5708)"}
    - {id: 3, motion: expression, size: [0.4, 0.4, 0.4], x: "7*cos(0.25*t + 3.1416)", y: "7*sin(0.25*t + 3.1416)", z: "1.3 + 0.3*sin(0.5*t + 3.1416)"}
    - {id: 4, motion: expression, size: [0.4, 0.4, 0.4], x: "7*cos(0.25*t + 4.7124)", y: "7*sin(0.25*t + 4.7124)", z: "1.3 + 0.3*sin(0.5*t + 4.7124)"}
sensing: {plugin: sim_mocap, rate: 100, noise: isotropic, sigma: 0.05}
predictors:
  pof: {plugin: kf_cv}
planners:
  mader: {plugin: mader, v_max: [0.7, 0.7, 0.7], a_max: [4, 4, 4], j_max: [10, 10, 10], planning_radius: 6.0}
outputs:
  log: {plugin: run_log}
agents:
  - {name: uav0, start: [20.0000, 0.0000, 1.0], goal: [-20.0000, -0.0000, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav1, start: [19.6157, 3.9018, 1.6], goal: [-19.6157, -3.9018, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav2, start: [18.4776, 7.6537, 1.0], goal: [-18.4776, -7.6537, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav3, start: [16.6294, 11.1114, 1.6], goal: [-16.6294, -11.1114, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav4, start: [14.1421, 14.1421, 1.0], goal: [-14.1421, -14.1421, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav5, start: [11.1114, 16.6294, 1.6], goal: [-11.1114, -16.6294, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav6, start: [7.6537, 18.4776, 1.0], goal: [-7.6537, -18.4776, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav7, start: [3.9018, 19.6157, 1.6], goal: [-3.9018, -19.6157, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav8, start: [0.0000, 20.0000, 1.0], goal: [-0.0000, -20.0000, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav9, start: [-3.9018, 19.6157, 1.6], goal: [3.9018, -19.6157, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav10, start: [-7.6537, 18.4776, 1.0], goal: [7.6537, -18.4776, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav11, start: [-11.1114, 16.6294, 1.6], goal: [11.1114, -16.6294, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav12, start: [-14.1421, 14.1421, 1.0], goal: [14.1421, -14.1421, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav13, start: [-16.6294, 11.1114, 1.6], goal: [16.6294, -11.1114, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav14, start: [-18.4776, 7.6537, 1.0], goal: [18.4776, -7.6537, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav15, start: [-19.6157, 3.9018, 1.6], goal: [19.6157, -3.9018, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav16, start: [-20.0000, 0.0000, 1.0], goal: [20.0000, -0.0000, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav17, start: [-19.6157, -3.9018, 1.6], goal: [19.6157, 3.9018, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav18, start: [-18.4776, -7.6537, 1.0], goal: [18.4776, 7.6537, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav19, start: [-16.6294, -11.1114, 1.6], goal: [16.6294, 11.1114, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav20, start: [-14.1421, -14.1421, 1.0], goal: [14.1421, 14.1421, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav21, start: [-11.1114, -16.6294, 1.6], goal: [11.1114, 16.6294, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav22, start: [-7.6537, -18.4776, 1.0], goal: [7.6537, 18.4776, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav23, start: [-3.9018, -19.6157, 1.6], goal: [3.9018, 19.6157, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav24, start: [-0.0000, -20.0000, 1.0], goal: [0.0000, 20.0000, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav25, start: [3.9018, -19.6157, 1.6], goal: [-3.9018, 19.6157, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav26, start: [7.6537, -18.4776, 1.0], goal: [-7.6537, 18.4776, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav27, start: [11.1114, -16.6294, 1.6], goal: [-11.1114, 16.6294, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav28, start: [14.1421, -14.1421, 1.0], goal: [-14.1421, 14.1421, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav29, start: [16.6294, -11.1114, 1.6], goal: [-16.6294, 11.1114, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav30, start: [18.4776, -7.6537, 1.0], goal: [-18.4776, 7.6537, 1.0], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
  - {name: uav31, start: [19.6157, -3.9018, 1.6], goal: [-19.6157, 3.9018, 1.6], radius: 0.15, perception_range: 8.0, predictor: pof, planner: mader}
