# A static forest along the route (configs/scenarios/forest.yaml: 30 random trees, known to the
# planners as static boxes, drawn afresh for every seed), alone and with 5 obstacles on random
# paths at 2 m/s crossing the route (the generic sweep over world.layout.count), nominal sensing,
# MADER and EGO on hold_last, the POF and the oracle, 20 seeds a cell (240 runs). A tree hit is an
# obstacle collision. `foresight bench configs/bench/forest.yaml` writes
# out/bench/forest/summary.md; docs/benchmarks.md ("A forest") has the figures.
pipeline: ../scenarios/forest.yaml
algorithms:
  MADER: {predictor: hold, planner: mader}
  POF+MADER: {predictor: pof, planner: mader}
  ORACLE+MADER: {predictor: oracle, planner: mader}
  EGO: {predictor: hold, planner: ego}
  POF+EGO: {predictor: pof, planner: ego}
  ORACLE+EGO: {predictor: oracle, planner: ego}
sweep:
  world.layout.count: [0, 5]
seeds: {first: 1, count: 20}
run_time_limit: 300
pairs:
  - [POF+MADER, MADER]
  - [POF+EGO, EGO]
  - [EGO, MADER]
