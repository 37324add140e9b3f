# MADER's headline setting at four swarm sizes (configs/scenarios/swarm_scale.yaml): 4, 8, 16 and
# 32 agents swapping through the centre of a 10 m sphere among 25 moving obstacles (trefoil knots
# at 1.5 m/s), each agent on the POF, staggered replans; mader, rmader and ego; the agent count is
# one swept key of the pipeline's agent generator. 10 seeds a cell (120 runs; a 32-agent run takes
# about a minute of CPU). `foresight bench configs/bench/swarm_scale.yaml` writes
# out/bench/swarm_scale/summary.md; docs/benchmarks.md ("Swarm scale") has the figures.
pipeline: ../scenarios/swarm_scale.yaml
algorithms:
  MADER: {planner: mader}
  RMADER: {planner: rmader}
  EGO: {planner: ego}
sweep:
  agents.count: [4, 8, 16, 32]
seeds: {first: 1, count: 10}
run_time_limit: 900
pairs:
  - [RMADER, MADER]
  - [EGO, MADER]
