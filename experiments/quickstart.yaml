# Quickstart: an R-MAX-like agent (tabular model + value iteration) learns
# Two Rooms (book Sec. 6.4). known_count 3 = R-MAX m: enough visits to see the
# 0.8/0.1/0.1 slip before a state-action counts as known. Run: texplore run experiments/quickstart.yaml
name: quickstart
description: R-MAX-like agent (tabular model, value iteration) on Two Rooms
env:
  name: two_rooms
agent:
  model:
    name: tabular_model
    params: {known_count: 3, optimistic: true}
  planner:
    name: value_iteration
    params: {epsilon: 0.001}
  explorer: greedy
architecture:
  type: sequential
  deterministic: true
  rollouts_per_step: 1000   # value iteration reads this as its sweep budget
experiment:
  trials: 10
  episodes: 100
  seed: 1
  output: results/quickstart
