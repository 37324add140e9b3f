# The paper's simulated scenario (section V-C) as the base pipeline of the Table 1 and Table 2
# benches: one agent flies 90 m between start and goal while 5 obstacles (0.3 m boxes) cross its
# route; perception range 10 m; the paper's limits v 10, a 20, j 30 per axis. The benches set the
# layout's motion and speed and the sensing noise; each algorithm picks one of the predictors
# below for the agent. Run it alone with `foresight run configs/scenarios/paper_crossing.yaml`
# (MADER on the sinusoid at 5 m/s, no sensing noise).
seed: 1
clock: {mode: sim, step: 0.01, max_duration: 40}
# Every replan is charged 0.05 s of simulated time. The wall-clock budget of plan() is set far above
# any replan's compute time (ms) so that it never binds: a binding wall-clock deadline would make
# a run's result depend on the machine's speed and load (e.g. under the sanitizers).
planning: {latency: fixed, fixed_latency: 0.05, budget: 60}

world:
  layout: {count: 5, motion: sinusoid, speed: 5.0, size: [0.3, 0.3, 0.3], nominal_speed: 8.0, nominal_acceleration: 20.0}

sensing: {plugin: sim_mocap, rate: 100, noise: none}

predictors:
  hold: {plugin: hold_last}                                # MADER: the obstacle stays where it was last seen
  pof: {plugin: kf_cv, initialisation: single_point}       # POF: the paper's constant-velocity Kalman filter
  # Ours: the same filter with q per axis, raised while an axis's innovations exceed what the
  # filter predicts (a vertical oscillation), from a lower floor (q 1 instead of 5).
  pof_adaptive: {plugin: kf_cv, initialisation: single_point, accel_noise_density: 1.0, process_noise: adaptive}
  imm: {plugin: imm}                                       # IMM: cv, ca and ct models mixed (plugins/predictors/imm)
  # The IMM without its constant-acceleration mode: over T_plan = 2 s, ca extrapolates an
  # acceleration that these motions reverse within a period (docs/benchmarks.md, "IMM").
  imm_cv_ct: {plugin: imm, models: "cv, ct"}
  oracle: {plugin: oracle}                                 # the true future: the ceiling

planners:
  # configs/default.yaml explains R_a 10, factor_alloc 1.5, separation_pieces 4 and uncertainty_cap 0.05.
  mader:
    plugin: mader
    v_max: [10, 10, 10]
    a_max: [20, 20, 20]
    j_max: [30, 30, 30]
    planning_radius: 10.0
    factor_alloc: 1.5
    separation_pieces: 4
    uncertainty_cap: 0.05
  # RMADER (the same library): mader's settings above, with its delay check (default 75 ms, the
  # RMADER paper's delta_DC without introduced delay). Alone in this scenario, it differs from MADER
  # only by starting each plan delta_DC later (times factor_alpha).
  rmader:
    plugin: rmader
    v_max: [10, 10, 10]
    a_max: [20, 20, 20]
    j_max: [30, 30, 30]
    planning_radius: 10.0
    factor_alloc: 1.5
    separation_pieces: 4
    uncertainty_cap: 0.05
  # EGO-style planner (plugins/planners/ego): EGO-Swarm's defaults but the paper's limits; the
  # horizon 7.5 m (EGO's) stays inside the 10 m perception range.
  ego:
    plugin: ego
    max_vel: 10.0
    max_acc: 20.0

agents:
  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], radius: 0.15, perception_range: 10.0, replan_period: 0.1,
     predictor: hold, planner: mader}
