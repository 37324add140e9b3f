# Motions nobody tuned for: the paper's crossing scenario (configs/scenarios/paper_crossing.yaml)
# with obstacles on smooth random paths drawn afresh for every obstacle of every seed (that file's
# random_fourier and stop_and_go: random Fourier series of three harmonics per axis with a random
# time warp, which turns them, speeds them up and slows them down, or with stop_and_go halts them
# two or three times a period), at 1, 3 and 5 m/s mean speed, under nominal and sigma 0.2 sensing:
# every predictor with MADER, the oracle, EGO, POF+EGO and ORACLE+EGO, 30 seeds a cell (3240
# runs). Each seed is a sample: its layout, paths and noise are its own (the bench warns when two
# seeds are not).
# `foresight bench configs/bench/random_motions.yaml` writes out/bench/random_motions/summary.md;
# docs/benchmarks.md ("Random motions") has the figures.
pipeline: ../scenarios/paper_crossing.yaml
algorithms:
  MADER: {predictor: hold, planner: mader}
  POF+MADER: {predictor: pof, planner: mader}
  POF(adaptive)+MADER: {predictor: pof_adaptive, planner: mader}
  IMM+MADER: {predictor: imm, planner: mader}
  IMM(cv+ct)+MADER: {predictor: imm_cv_ct, planner: mader}
  ORACLE+MADER: {predictor: oracle, planner: mader}
  EGO: {predictor: hold, planner: ego}
  POF+EGO: {predictor: pof, planner: ego}
  ORACLE+EGO: {predictor: oracle, planner: ego}
motions: [random_fourier, stop_and_go]
speeds: [1, 3, 5]
noise:
  - {name: nominal, noise: none}
  - {name: sigma 0.2, noise: isotropic, sigma: 0.2}
# The referee's floor at z = 0, which the paper's scenario (and Table 1) leaves out: a dodge
# under an obstacle into the ground fails the run. One value: a column of the tables, no more runs.
sweep:
  world.bounds.floor: [0]
seeds: {first: 1, count: 30}
run_time_limit: 300
pairs:
  - [POF+MADER, MADER]
  - [POF(adaptive)+MADER, MADER]
  - [POF(adaptive)+MADER, POF+MADER]
  - [IMM+MADER, POF+MADER]
  - [IMM(cv+ct)+MADER, POF+MADER]
  - [ORACLE+MADER, POF+MADER]
  - [POF+EGO, EGO]
  - [ORACLE+EGO, POF+EGO]
