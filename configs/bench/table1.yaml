# The paper's Table 1: MADER, POF+MADER, ORACLE+MADER, EGO, POF+EGO and RMADER, POF+RMADER, with
# our adaptive POF and the IMM predictor, on the four obstacle motions at 1, 3, 5 and 10 m/s, 10
# seeds a cell (1600 runs), on the scenario of configs/scenarios/paper_crossing.yaml with nominal
# (noise-free) sensing. `foresight bench configs/bench/table1.yaml` writes out/bench/table1/summary.md;
# docs/benchmarks.md puts our figures beside the paper's.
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
  RMADER: {predictor: hold, planner: rmader}
  POF+RMADER: {predictor: pof, planner: rmader}
motions: [straight, sinusoid, vertical_wave, trefoil]
speeds: [1, 3, 5, 10]
seeds: {first: 1, count: 10}
run_time_limit: 300
pairs:
  - [POF+MADER, MADER]
  - [POF(adaptive)+MADER, MADER]
  - [POF(adaptive)+MADER, POF+MADER]
  - [ORACLE+MADER, POF(adaptive)+MADER]
  - [IMM+MADER, POF+MADER]
  - [IMM(cv+ct)+MADER, POF+MADER]
  - [POF+EGO, EGO]
  - [POF+RMADER, RMADER]
