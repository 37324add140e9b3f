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
  # No floor: the paper's simulation is open space, and Tables 1 and 2 keep it. With the
  # referee's default floor at z = 0, 270 of Table 1's 1600 runs leave it (dodging under an
  # obstacle; docs/benchmarks.md, "The floor"); configs/bench/random_motions.yaml sets it.
  bounds: {floor: none}
  # Motions nobody tuned for (configs/bench/random_motions.yaml): smooth random paths drawn afresh
  # for every obstacle of every seed, random Fourier series of three harmonics per axis on a 20 s
  # period of their own clock, with a random time warp (the obstacle speeds up and slows down).
  # Written in the layout's frame: x points back along the route (at the agent coming), y to its
  # side, z up; own time 0 falls on the encounter. The layout retimes them to its speed (their
  # mean speed over the period) and moves them onto the route; the paper's four motions above are
  # not affected. docs/world.md has the expression motion's keys.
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
        kw: {choice: [2, 3]}        # warp cycles per period
        pw: {uniform: [0, 6.283185307179586]}
        c: {uniform: [0, 0.6]}      # how far the warp speeds up and slows down (1: stops)
      definitions: &fourier_definitions
        om: "2*_pi/20"
        w: "t - c*sin(kw*om*t + pw)/(kw*om)"
      x: &fourier_x "ax1*sin(om*w + px1) + ax2*sin(2*om*w + px2) + ax3*sin(3*om*w + px3)"
      y: &fourier_y "ay1*sin(om*w + py1) + ay2*sin(2*om*w + py2) + ay3*sin(3*om*w + py3)"
      z: &fourier_z "az1*sin(om*w + pz1) + az2*sin(2*om*w + pz2) + az3*sin(3*om*w + pz3)"
    # The same paths with full stops: with c = 1 the warp's rate 1 - cos(...) reaches 0 two or
    # three times a period, so the obstacle halts, then accelerates again.
    stop_and_go:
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
        kw: {choice: [2, 3]}        # warp cycles per period
        pw: {uniform: [0, 6.283185307179586]}
        c: 1
      definitions: *fourier_definitions
      x: *fourier_x
      y: *fourier_y
      z: *fourier_z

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
