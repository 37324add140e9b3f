# The command-line tests' bench: a whole sweep (2 algorithms x 2 motions x 2 speeds x 2 noise x
# 3 seeds = 48 runs) over a pipeline cheap enough to run three times per test pass.
# configs/bench/smoke.yaml is the same sweep with MADER on the paper's route (tests/bench).
pipeline: sweep_pipeline.yaml
algorithms:
  HOLD: {predictor: hold}
  POF: {predictor: pof}
motions: [straight, sinusoid]
speeds: [1, 5]
noise:
  - {name: none, noise: none}
  - {name: sigma 0.2, noise: isotropic, sigma: 0.2}
seeds: 3
run_time_limit: 120
pairs:
  - [POF, HOLD]
