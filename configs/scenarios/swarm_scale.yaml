# MADER's headline setting (configs/bench/swarm_scale.yaml): a swarm of agents swapping through
# the centre of a 10 m sphere (each flies to its antipodal point; the agent generator places N of
# them evenly on the sphere, `agents.count`) among 25 moving obstacles, trefoil knots (MADER's
# dynamic obstacles: 0.8 m boxes) at random places inside the sphere's central 12 m cube, each
# with its own random phase and scale, at 1.5 m/s. The agents plan on the POF (kf_cv) forecasts,
# with the limits of the RMADER delay bench and staggered replans, as agents on their own
# computers are not synchronised. `foresight run configs/scenarios/swarm_scale.yaml` flies 4
# agents with MADER.
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 60}
planning: {latency: fixed, fixed_latency: 0.05, budget: 60, replan_phase: staggered}

world:
  motions:
    trefoil_here:
      motion: expression
      speed_window: [0, 6.283185307179586]
      parameters:
        cx: {uniform: [-6, 6]}
        cy: {uniform: [-6, 6]}
        cz: {uniform: [5, 17]}
        s: {uniform: [0.8, 1.2]}
        phase: {uniform: [0, 6.283185307179586]}
      definitions:
        tau: "t + phase"
      x: "cx + s*(sin(tau) + 2*sin(2*tau))"
      y: "cy + s*(cos(tau) - 2*cos(2*tau))"
      z: "cz - s*sin(3*tau)"
  groups:
    - {motion: trefoil_here, count: 25, first_id: 100, size: [0.8, 0.8, 0.8], speed: 1.5}

sensing: {plugin: sim_mocap, rate: 100, noise: none}

predictors:
  pof: {plugin: kf_cv, initialisation: single_point}

planners:
  mader: {plugin: mader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30]}
  rmader: {plugin: rmader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], j_max: [30, 30, 30]}
  ego: {plugin: ego, max_vel: 2.5, max_acc: 9.6}

agents: {swap: sphere, count: 4, formation_radius: 10, center: [0, 0, 11], name: uav, radius: 0.15,
         perception_range: 10.0, replan_period: 0.1, predictor: pof, planner: mader}
