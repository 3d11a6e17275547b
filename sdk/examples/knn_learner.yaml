# TEXPLORE's factored model (texplore_model) built from k-nearest-neighbour
# learners instead of random forests of C4.5 trees, on the built-in Two Rooms
# (book Sec. 6.4), planned with UCT and acted on greedily.
# After building this folder (README.md), run from here:
#   texplore run knn_learner.yaml
# knn_learner is found through `plugins.paths` (relative to this file); the
# env, the model, the planner and the explorer are the host's built-ins.
#
# integer_inputs: categorical compares the cell and the action inputs
# exactly, so once an (s, a) was seen 5 times its prediction is the empirical
# distribution of its own outcomes (the 0.8/0.1/0.1 slip). To use kNN as the
# members of TEXPLORE's random forest instead (each member dropping inputs
# with the forest's feature_drop), write
#   learner: {name: random_forest, params: {trees: 5, tree: {name: knn_learner, params: {k: 3}}}}
name: knn_learner_two_rooms
description: texplore_model of knn_learner learners, UCT and greedy on Two Rooms
plugins:
  paths: [build/plugins]
env:
  name: two_rooms
agent:
  model:
    name: texplore_model
    params:
      learner:
        name: knn_learner
        params: {k: 5, integer_inputs: categorical, max_examples: 1000}
  planner:
    name: uct_planner
    params: {max_depth: 30}
  explorer: greedy
architecture:
  type: sequential
  deterministic: true
  rollouts_per_step: 100
experiment:
  trials: 3
  episodes: 20
  seed: 1
  output: results/knn_learner
