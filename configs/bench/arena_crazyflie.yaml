# The paper's real-world comparison (Table 3, section V-E) in simulation: MADER against POF+MADER
# in the 6.23 x 3.6 x 2.2 m Crazyflie arena of configs/arena_crazyflie.yaml, two obstacle drones on
# the four motions (the straight line twice: head-on, and moved sideways by a lateral offset
# drawn per seed) at 0.5, 1.0 and 1.5 m/s, the paper's measured Crazyflie localisation noise,
# 10 seeds a cell as the paper's 10 flights (300 runs). `foresight bench
# configs/bench/arena_crazyflie.yaml` writes out/bench/arena_crazyflie/summary.md; docs/benchmarks.md
# puts our figures beside the paper's Table 3.
pipeline: ../arena_crazyflie.yaml
algorithms:
  MADER: {predictor: hold, planner: mader}
  POF+MADER: {predictor: pof, planner: mader}
# straight is head-on (the paper's line, along the agent's route); straight_offset moves it
# sideways by a drawn offset (configs/arena_crazyflie.yaml).
motions: [straight, straight_offset, sinusoid, vertical_wave, trefoil]
speeds: [0.5, 1.0, 1.5]
seeds: {first: 1, count: 10}
run_time_limit: 120
pairs:
  - [POF+MADER, MADER]
