# Preset: parallel value iteration (book Sec. 5.4, Fig. 5.18): value
# iteration running in RTMBA's planning thread while the agent acts, at 10
# Hz, on the values of the last run that converged; R-MAX's tabular model
# (m = 5). The env and experiment around it are the car with random targets,
# scaled down.
name: parallel_value_iteration
description: "Parallel value iteration in RTMBA at 10 Hz, tabular R-MAX model (car)"
env: {name: vehicle_velocity, params: {targets: random}}
agent:
  model: {name: tabular_model, params: {known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
  planner: {name: value_iteration, params: {mode: parallel, epsilon: 0.01, nbins: [12, 12, 10, 4]}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}
experiment: {trials: 1, episodes: 3, seed: 518, output: results/presets/parallel_value_iteration}
