# The delay benchmark of the RMADER paper ("Robust MADER: Decentralized Multiagent Trajectory
# Planner Robust to Communication Delay in Dynamic Environments", RA-L): 10 agents on a 10 m circle
# swap to their antipodal points with every message between agents delayed by 0, 50, 100, 200 or
# 300 ms; RMADER's delay check is delta_DC = delay + 75 ms. MADER against RMADER (and EGO), 20
# seeds a cell. A run succeeds when every agent arrives without touching another (there are no
# obstacles), so the success rate is the collision-free rate; navigation_duration is the travel
# time. Each delay has its own pipeline in rmader_delay/ (the bench sweeps algorithms, not comm
# settings). `foresight bench configs/bench/rmader_delay.yaml` writes
# out/bench/rmader_delay/summary.md; docs/benchmarks.md ("RMADER and delays") has the figures.
pipeline: rmader_delay/delay_000ms.yaml
algorithms:
  MADER 0 ms: {pipeline: rmader_delay/delay_000ms.yaml, planner: mader}
  RMADER 0 ms: {pipeline: rmader_delay/delay_000ms.yaml, planner: rmader}
  EGO 0 ms: {pipeline: rmader_delay/delay_000ms.yaml, planner: ego}
  MADER 50 ms: {pipeline: rmader_delay/delay_050ms.yaml, planner: mader}
  RMADER 50 ms: {pipeline: rmader_delay/delay_050ms.yaml, planner: rmader}
  EGO 50 ms: {pipeline: rmader_delay/delay_050ms.yaml, planner: ego}
  MADER 100 ms: {pipeline: rmader_delay/delay_100ms.yaml, planner: mader}
  RMADER 100 ms: {pipeline: rmader_delay/delay_100ms.yaml, planner: rmader}
  EGO 100 ms: {pipeline: rmader_delay/delay_100ms.yaml, planner: ego}
  MADER 200 ms: {pipeline: rmader_delay/delay_200ms.yaml, planner: mader}
  RMADER 200 ms: {pipeline: rmader_delay/delay_200ms.yaml, planner: rmader}
  EGO 200 ms: {pipeline: rmader_delay/delay_200ms.yaml, planner: ego}
  MADER 300 ms: {pipeline: rmader_delay/delay_300ms.yaml, planner: mader}
  RMADER 300 ms: {pipeline: rmader_delay/delay_300ms.yaml, planner: rmader}
  EGO 300 ms: {pipeline: rmader_delay/delay_300ms.yaml, planner: ego}
seeds: {first: 1, count: 20}
run_time_limit: 600
pairs:
  - [RMADER 0 ms, MADER 0 ms]
  - [RMADER 50 ms, MADER 50 ms]
  - [RMADER 100 ms, MADER 100 ms]
  - [RMADER 200 ms, MADER 200 ms]
  - [RMADER 300 ms, MADER 300 ms]
