# A motion of the user's own, benched with nothing generated (tests/bench, the custom-motion
# test): the short route of short_route.yaml crossed by 3 obstacles flying `weave`, a loop whose
# radius, lobes and time warp are drawn for every obstacle of every seed, placed on the route by
# the layout and retimed to the bench's speed. Noise-free sensing: the seeds still differ, by
# their layouts and draws.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 15}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60}
world:
  layout: {count: 3, motion: weave, speed: 3.0, size: [0.3, 0.3, 0.3], nominal_speed: 8.0, nominal_acceleration: 20.0}
  motions:
    weave:
      motion: expression
      speed_window: [0, 6.283185307179586]
      parameters: {r: {uniform: [1, 3]}, k: {choice: [1, 2]}, c: {uniform: [0, 0.5]}}
      definitions: {w: "t - c*sin(t)"}
      x: "r*cos(k*w)"
      y: "r*sin(k*w)"
      z: "0.3*sin(w)"
sensing: {plugin: sim_mocap, rate: 100, noise: none}
predictors:
  hold: {plugin: hold_last}
  pof: {plugin: kf_cv, initialisation: single_point}
planners:
  mader: {plugin: mader, v_max: [10, 10, 10], a_max: [20, 20, 20], j_max: [30, 30, 30], planning_radius: 10.0, factor_alloc: 1.5}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [30, 0, 1], radius: 0.15, perception_range: 10.0, replan_period: 0.1,
     predictor: hold, planner: mader}
