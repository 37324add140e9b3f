# A static forest along the route (configs/bench/forest.yaml): 30 trees (square trunks of 0.3 to
# 0.6 m, the boxes round upright cylinders, 4 m tall) drawn afresh for every seed in the 44 x 8 m
# strip between 8 and 52 m of the agent's 60 m route, at least 2 m from its start and goal. The
# trees are known to the planners as static boxes (world.static_boxes, a map: EGO-Planner's home
# ground; MADER treats them as static obstacles), not sensed. The crossing layout adds obstacles
# on random paths (paper_crossing.yaml's random_fourier) at 2 m/s; the bench sweeps their count
# (0: the forest alone). The agent has the paper's limits but flies at most 5 m/s among the trees,
# between the ground and a canopy at 3.5 m (the world's bounds, which the referee holds every
# flight to; mader knows them as its workspace, ego has no such setting).
# `foresight run configs/scenarios/forest.yaml` flies MADER through seed 1's forest.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 60}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60}

world:
  forest:
    count: 30
    x: [8, 52]
    y: [-4, 4]
    ground: 0
    width: {uniform: [0.3, 0.6]}
    height: 4
    keep_clear: 2
  bounds: {min: [-5, -10, 0], max: [65, 10, 3.5]}
  layout: {count: 5, motion: random_fourier, speed: 2.0, size: [0.3, 0.3, 0.3], nominal_speed: 4.0, nominal_acceleration: 10.0}
  motions:
    random_fourier:
      motion: expression
      speed_window: [0, 20]
      parameters:
        ax1: {normal: [0, 3.0]}
        ax2: {normal: [0, 1.5]}
        ax3: {normal: [0, 0.75]}
        ay1: {normal: [0, 3.0]}
        ay2: {normal: [0, 1.5]}
        ay3: {normal: [0, 0.75]}
        az1: {normal: [0, 0.4]}
        az2: {normal: [0, 0.2]}
        az3: {normal: [0, 0.1]}
        px1: {uniform: [0, 6.283185307179586]}
        px2: {uniform: [0, 6.283185307179586]}
        px3: {uniform: [0, 6.283185307179586]}
        py1: {uniform: [0, 6.283185307179586]}
        py2: {uniform: [0, 6.283185307179586]}
        py3: {uniform: [0, 6.283185307179586]}
        pz1: {uniform: [0, 6.283185307179586]}
        pz2: {uniform: [0, 6.283185307179586]}
        pz3: {uniform: [0, 6.283185307179586]}
        kw: {choice: [2, 3]}
        pw: {uniform: [0, 6.283185307179586]}
        c: {uniform: [0, 0.6]}
      definitions:
        om: "2*_pi/20"
        w: "t - c*sin(kw*om*t + pw)/(kw*om)"
      x: "ax1*sin(om*w + px1) + ax2*sin(2*om*w + px2) + ax3*sin(3*om*w + px3)"
      y: "ay1*sin(om*w + py1) + ay2*sin(2*om*w + py2) + ay3*sin(3*om*w + py3)"
      z: "az1*sin(om*w + pz1) + az2*sin(2*om*w + pz2) + az3*sin(3*om*w + pz3)"

sensing: {plugin: sim_mocap, rate: 100, noise: none}

predictors:
  hold: {plugin: hold_last}
  pof: {plugin: kf_cv, initialisation: single_point}
  oracle: {plugin: oracle}

planners:
  mader:
    plugin: mader
    v_max: [5, 5, 5]
    a_max: [20, 20, 20]
    j_max: [30, 30, 30]
    planning_radius: 10.0
    factor_alloc: 1.5
    separation_pieces: 4
    uncertainty_cap: 0.05
    workspace_min: [-5, -10, 0]
    workspace_max: [65, 10, 3.5]
  ego:
    plugin: ego
    max_vel: 5.0
    max_acc: 20.0

agents:
  - {name: uav0, start: [0, 0, 1], goal: [60, 0, 1], radius: 0.15, perception_range: 10.0, replan_period: 0.1,
     predictor: hold, planner: mader}
