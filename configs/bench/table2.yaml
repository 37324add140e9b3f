# The paper's Table 2: the sinusoid under localisation noise, isotropic sigma 0.2 to 0.5 m and the
# per-axis bias and variance the paper measured on a Crazyflie (section IV-D), at 1, 3, 5 and
# 10 m/s, 10 seeds a cell (600 runs). Every algorithm of a seed sees the same noise draws.
pipeline: ../scenarios/paper_crossing.yaml
algorithms:
  MADER: {predictor: hold, planner: mader}
  POF+MADER: {predictor: pof, planner: mader}
  POF(adaptive)+MADER: {predictor: pof_adaptive, planner: mader}
motions: [sinusoid]
speeds: [1, 3, 5, 10]
noise:
  - {name: sigma 0.2, noise: isotropic, sigma: 0.2}
  - {name: sigma 0.3, noise: isotropic, sigma: 0.3}
  - {name: sigma 0.4, noise: isotropic, sigma: 0.4}
  - {name: sigma 0.5, noise: isotropic, sigma: 0.5}
  - {name: crazyflie, noise: crazyflie}
seeds: {first: 1, count: 10}
run_time_limit: 300
pairs:
  - [POF+MADER, MADER]
  - [POF(adaptive)+MADER, MADER]
