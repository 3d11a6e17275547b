# Preset: R-MAX (Brafman and Tennenholtz; book Secs. 6.1.2 and 6.4 with m = 10): a tabular
# model that predicts an absorbing state worth rmax / (1 - gamma) for every state-action
# tried fewer than m times, planned on exactly by value iteration, greedy action choice.
# The agent block is the preset; the env and experiment around it are Sec. 6.1.2's Taxi,
# scaled down (the book: 30 trials, 200 episodes).
name: rmax
description: "R-MAX, m = 10: tabular model, value iteration, greedy (Taxi)"
env: taxi
agent:
  model: {name: tabular_model, params: {known_count: 10, optimistic: true}}
  planner: {name: value_iteration, params: {epsilon: 0.001}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 1000}
experiment: {trials: 2, episodes: 20, seed: 612, output: results/presets/rmax}
