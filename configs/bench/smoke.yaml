# A bench small enough for CI (32 runs): MADER and POF+MADER on two motions at two speeds, under
# no noise and sigma 0.2, 2 seeds. tests/bench checks its tables; run it by hand with
# `foresight bench configs/bench/smoke.yaml`.
pipeline: ../scenarios/paper_crossing.yaml
algorithms:
  MADER: {predictor: hold}
  POF+MADER: {predictor: pof}
motions: [straight, sinusoid]
speeds: [1, 5]
noise:
  - {name: none, noise: none}
  - {name: sigma 0.2, noise: isotropic, sigma: 0.2}
seeds: 2
run_time_limit: 120
pairs:
  - [POF+MADER, MADER]
