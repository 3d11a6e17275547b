# Preset: Dyna-Q (Sutton and Barto 1998, Sec. 9.2) with the book's N = 1000
# simulated Q-updates per step (Sec. 5.4) from a tabular model of the
# experiences, epsilon-greedy 0.1. In RTMBA (deterministic: false) the same
# agent is RT-Dyna: as many updates as fit before each action.
name: dyna
description: "Dyna-Q, N = 1000, tabular model, epsilon-greedy 0.1 (Two Room)"
env: two_rooms
agent:
  model: {name: tabular_model, params: {optimistic: false}}
  planner: {name: q_learning, params: {alpha: 0.3, nbins: [0], dyna_updates: 1000}}
  explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 1000}
experiment: {trials: 2, episodes: 20, seed: 54, output: results/presets/dyna}
