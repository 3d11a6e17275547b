# TEXPLORE on the Acrobot (package example_pendulums): forests of M5
# regression trees, UCT on a 10-bin grid per feature, deterministic mode.
# Run: texplore reproduce example_pendulums/acrobot_texplore
name: acrobot_texplore
description: "Acrobot swing-up: TEXPLORE with M5 forests (package example_pendulums)"
env: {name: acrobot, params: {max_steps: 500}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [10]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 10, seed: 1, output: results/acrobot_texplore}
plot:
  window: 1
  title: "Acrobot, TEXPLORE"
