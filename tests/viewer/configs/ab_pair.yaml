# The A/B pair of the viewer's browser test (tests/viewer): MADER (hold_last forecasts) against
# POF+MADER on the paper's crossing with sinusoidal obstacles at 5 m/s, seed 4, where MADER hits
# an obstacle and POF+MADER does not (Table 1's runs.csv). Two runs of about 12 s each.
pipeline: ../../../configs/scenarios/paper_crossing.yaml
algorithms:
  MADER: {predictor: hold, planner: mader}
  POF+MADER: {predictor: pof, planner: mader}
motions: [sinusoid]
speeds: [5]
seeds: {first: 4, count: 1}
pairs: [[POF+MADER, MADER]]
