# The swarm scaling bench (issue 20): MADER's headline setting, 32 agents swapping to their
# antipodal points on a 12 m sphere past 25 moving obstacles with the POF and staggered replans,
# and the same at 4, 8 and 16 agents (swarm/agents_NN.yaml). timing.csv has each run's CPU and
# wall time and planning threads; docs/benchmarks.md ("Swarms and threads") has the figures and
# the commands. Results do not depend on --threads.
pipeline: swarm/agents_32.yaml
algorithms:
  MADER 4: {pipeline: swarm/agents_04.yaml, planner: mader}
  MADER 8: {pipeline: swarm/agents_08.yaml, planner: mader}
  MADER 16: {pipeline: swarm/agents_16.yaml, planner: mader}
  MADER 32: {pipeline: swarm/agents_32.yaml, planner: mader}
seeds: {first: 1, count: 1}
run_time_limit: 1200
