# R-MAX-like agent (tabular model + value iteration) on the chain walk.
# After building this folder (README.md), run from here:
#   texplore run chain_walk.yaml
# The plugin is found through `plugins.paths` (relative to this file).
name: chain_walk_rmax
description: tabular R-MAX-like agent on the 5-state chain with slip 0.2
plugins:
  paths: [build/plugins]
env:
  name: chain_walk
  params: {length: 5, slip: 0.2, max_steps: 1000}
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
  rollouts_per_step: 1000
experiment:
  trials: 3
  episodes: 5
  seed: 1
  output: results/chain_walk
