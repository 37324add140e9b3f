# MADER's swarm setting at 32 agents (configs/bench/swarm.yaml): the agents start on a sphere of
# 12 m diameter centred at (0, 0, 7) (a Fibonacci lattice) and fly to their antipodal points, past
# 25 obstacles on straight lines through the sphere; the POF (kf_cv) forecasts them, replans are
# staggered and every message between agents is delayed by 20 ms. Generated alike for 4, 8, 16 and
# 32 agents: only the agents differ (the obstacles are the same in every file).
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 30}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60, replan_phase: staggered}
world:
  obstacles:
    - {id: 1, motion: straight, speed: 1.14, anchor: [-1.596, -3.769, 9.578], anchor_time: 11.05, heading: [0.826, -0.564, -0.144], size: [0.4, 0.4, 0.4]}
    - {id: 2, motion: straight, speed: 0.6, anchor: [-3.214, -1.585, 3.841], anchor_time: 5.19, heading: [-0.849, 0.528, 0.296], size: [0.4, 0.4, 0.4]}
    - {id: 3, motion: straight, speed: 0.84, anchor: [-3.794, 1.249, 4.136], anchor_time: 6.27, heading: [-0.408, 0.913, 0.245], size: [0.4, 0.4, 0.4]}
    - {id: 4, motion: straight, speed: 0.54, anchor: [1.465, -4.022, 6.932], anchor_time: 2.95, heading: [0.872, 0.49, 0.044], size: [0.4, 0.4, 0.4]}
    - {id: 5, motion: straight, speed: 0.62, anchor: [-0.902, -2.43, 5.754], anchor_time: 2.23, heading: [-0.367, -0.93, -0.202], size: [0.4, 0.4, 0.4]}
    - {id: 6, motion: straight, speed: 1.14, anchor: [2.334, -2.853, 4.504], anchor_time: 5.01, heading: [0.078, 0.997, -0.292], size: [0.4, 0.4, 0.4]}
    - {id: 7, motion: straight, speed: 1.14, anchor: [-1.524, -2.013, 7.514], anchor_time: 7.56, heading: [-0.946, 0.325, -0.208], size: [0.4, 0.4, 0.4]}
    - {id: 8, motion: straight, speed: 1.5, anchor: [0.993, 1.672, 10.244], anchor_time: 7.8, heading: [0.653, -0.758, 0.114], size: [0.4, 0.4, 0.4]}
    - {id: 9, motion: straight, speed: 1.49, anchor: [2.549, 2.286, 7.755], anchor_time: 10.39, heading: [-0.993, -0.122, -0.038], size: [0.4, 0.4, 0.4]}
    - {id: 10, motion: straight, speed: 1.23, anchor: [0.162, -0.144, 4.579], anchor_time: 11.53, heading: [-0.58, -0.814, -0.111], size: [0.4, 0.4, 0.4]}
    - {id: 11, motion: straight, speed: 0.96, anchor: [0.149, -1.829, 3.393], anchor_time: 5.34, heading: [-0.496, -0.868, -0.229], size: [0.4, 0.4, 0.4]}
    - {id: 12, motion: straight, speed: 1.16, anchor: [-0.021, -1.216, 5.299], anchor_time: 5.01, heading: [-0.046, 0.999, -0.248], size: [0.4, 0.4, 0.4]}
    - {id: 13, motion: straight, speed: 0.52, anchor: [1.444, 0.249, 6.008], anchor_time: 8.67, heading: [-0.999, -0.042, -0.293], size: [0.4, 0.4, 0.4]}
    - {id: 14, motion: straight, speed: 0.89, anchor: [2.473, 2.81, 5.482], anchor_time: 4.18, heading: [0.702, 0.712, -0.135], size: [0.4, 0.4, 0.4]}
    - {id: 15, motion: straight, speed: 1.15, anchor: [0.395, 2.643, 5.843], anchor_time: 6.49, heading: [-0.941, -0.339, 0.232], size: [0.4, 0.4, 0.4]}
    - {id: 16, motion: straight, speed: 1.41, anchor: [0.268, 0.66, 7.199], anchor_time: 4.96, heading: [-0.827, 0.562, 0.208], size: [0.4, 0.4, 0.4]}
    - {id: 17, motion: straight, speed: 1.38, anchor: [-0.997, 3.19, 8.26], anchor_time: 5.73, heading: [0.814, 0.581, -0.134], size: [0.4, 0.4, 0.4]}
    - {id: 18, motion: straight, speed: 1.08, anchor: [-2.902, 2.225, 10.335], anchor_time: 4.11, heading: [-0.972, 0.233, -0.24], size: [0.4, 0.4, 0.4]}
    - {id: 19, motion: straight, speed: 1.47, anchor: [-1.473, -4.622, 7.284], anchor_time: 9.15, heading: [0.884, -0.467, 0.028], size: [0.4, 0.4, 0.4]}
    - {id: 20, motion: straight, speed: 0.54, anchor: [-0.555, 1.957, 8.95], anchor_time: 9.5, heading: [0.809, 0.587, 0.289], size: [0.4, 0.4, 0.4]}
    - {id: 21, motion: straight, speed: 0.78, anchor: [-3.466, 2.321, 7.863], anchor_time: 2.5, heading: [-0.869, -0.494, -0.084], size: [0.4, 0.4, 0.4]}
    - {id: 22, motion: straight, speed: 0.75, anchor: [3.077, -2.869, 5.923], anchor_time: 10.01, heading: [0.628, -0.778, -0.062], size: [0.4, 0.4, 0.4]}
    - {id: 23, motion: straight, speed: 0.79, anchor: [2.737, 1.779, 10.62], anchor_time: 11.9, heading: [-0.421, 0.907, 0.165], size: [0.4, 0.4, 0.4]}
    - {id: 24, motion: straight, speed: 1.32, anchor: [0.418, 1.493, 3.886], anchor_time: 2.2, heading: [0.662, 0.75, -0.245], size: [0.4, 0.4, 0.4]}
    - {id: 25, motion: straight, speed: 1.18, anchor: [0.112, 1.707, 5.243], anchor_time: 5.5, heading: [0.16, -0.987, -0.296], size: [0.4, 0.4, 0.4]}
sensing: {plugin: sim_mocap, rate: 100, noise: isotropic, sigma: 0.05}
predictors:
  pof: {plugin: kf_cv}
comm: {delay: 0.02}
planners:
  mader: {plugin: mader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30]}
  rmader: {plugin: rmader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30], delay_check: 0.1}
  ego: {plugin: ego, max_vel: 2.5, max_acc: 9.6}
agents:
  - {name: uav0, start: [1.4882, 0.0000, 12.8125], goal: [-1.4882, -0.0000, 1.1875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav1, start: [-1.8703, 1.7133, 12.4375], goal: [1.8703, -1.7133, 1.5625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav2, start: [0.2815, -3.2081, 12.0625], goal: [-0.2815, 3.2081, 1.9375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav3, start: [2.2788, 2.9723, 11.6875], goal: [-2.2788, -2.9723, 2.3125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav4, start: [-4.1078, -0.7266, 11.3125], goal: [4.1078, 0.7266, 2.6875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav5, start: [3.8199, -2.4299, 10.9375], goal: [-3.8199, 2.4299, 3.0625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav6, start: [-1.2533, 4.6624, 10.5625], goal: [1.2533, -4.6624, 3.4375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav7, start: [-2.3429, -4.5112, 10.1875], goal: [2.3429, 4.5112, 3.8125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav8, start: [4.9784, 1.8181, 9.8125], goal: [-4.9784, -1.8181, 4.1875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav9, start: [-5.0678, 2.0919, 9.4375], goal: [5.0678, -2.0919, 4.5625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav10, start: [2.3881, -5.1032, 9.0625], goal: [-2.3881, 5.1032, 4.9375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav11, start: [1.7232, 5.4939, 8.6875], goal: [-1.7232, -5.4939, 5.3125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav12, start: [-5.0655, -2.9356, 8.3125], goal: [5.0655, 2.9356, 5.6875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav13, start: [5.7881, -1.2725, 7.9375], goal: [-5.7881, 1.2725, 6.0625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav14, start: [-3.4356, 4.8868, 7.5625], goal: [3.4356, -4.8868, 6.4375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav15, start: [-0.7707, -5.9473, 7.1875], goal: [0.7707, 5.9473, 6.8125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav16, start: [4.5857, 3.8648, 6.8125], goal: [-4.5857, -3.8648, 7.1875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav17, start: [-5.9685, 0.2468, 6.4375], goal: [5.9685, -0.2468, 7.5625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav18, start: [4.2007, -4.1803, 6.0625], goal: [-4.2007, 4.1803, 7.9375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav19, start: [-0.2704, 5.8484, 5.6875], goal: [0.2704, -5.8484, 8.3125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav20, start: [-3.6891, -4.4208, 5.3125], goal: [3.6891, 4.4208, 8.6875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav21, start: [5.5840, 0.7513, 4.9375], goal: [-5.5840, -0.7513, 9.0625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav22, start: [-4.5004, 3.1313, 4.5625], goal: [4.5004, -3.1313, 9.4375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav23, start: [1.1632, -5.1708, 4.1875], goal: [-1.1632, 5.1708, 9.8125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav24, start: [2.5273, 4.4105, 3.8125], goal: [-2.5273, -4.4105, 10.1875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav25, start: [-4.5995, -1.4674, 3.4375], goal: [4.5995, 1.4674, 10.5625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav26, start: [4.1098, -1.8988, 3.0625], goal: [-4.1098, 1.8988, 10.9375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav27, start: [-1.6105, 3.8482, 2.6875], goal: [1.6105, -3.8482, 11.3125], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav28, start: [-1.2676, -3.5243, 2.3125], goal: [1.2676, 3.5243, 11.6875], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav29, start: [2.8507, 1.4982, 1.9375], goal: [-2.8507, -1.4982, 12.0625], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav30, start: [-2.4527, 0.6465, 1.5625], goal: [2.4527, -0.6465, 12.4375], radius: 0.15, predictor: pof, planner: mader}
  - {name: uav31, start: [0.8049, -1.2518, 1.1875], goal: [-0.8049, 1.2518, 12.8125], radius: 0.15, predictor: pof, planner: mader}
