# Preset: NO-EXPLORATION (book Sec. 6.4): greedy with respect to a model of a single tree
# per feature, a "forest" of one tree that gets every experience (w = 1) and may split on
# every input (f = 0). The agent block is the preset; the env and experiment around it are
# Sec. 6.4's Taxi with the eight landmark seeds, scaled down (the book: 30 trials).
name: no_exploration
description: "NO-EXPLORATION: greedy on a single tree per feature (w = 1, f = 0), Taxi with seeds"
env: {name: taxi, params: {seeds: landmarks}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 1, sample_prob: 1, feature_drop: 0}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 2, episodes: 20, seed: 64, output: results/presets/no_exploration}
