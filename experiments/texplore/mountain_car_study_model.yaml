# Issue 14 item 1, the model's half: with the planner fixed at the study's best
# grid (UCT on 60 bins per feature, 100 rollouts per step, max_depth 100
# bootstrapped from max_a Q), one change per row to the M5 forest's members,
# the same 30 trial seeds as mountain_car_study*.yaml (30 trials, the book's
# count, 10 episodes, deterministic mode). The base row is
# mountain_car_study_bins.yaml's nbins_60 run again (it must repeat exactly).
#   model_inputs: all   the leaves' linear models use every input that varies
#                       in the node, not only those tested below it: on a
#                       young tree (a leaf or two) the default 'subtree' gives
#                       constant leaves, which cannot extrapolate velocity
#                       changes along the track
#   prune: false        answers from the grown tree's leaves (no M5 pruning)
#   relative: false     the model predicts the next state itself instead of
#                       its change from the current one
#   single_tree         one M5 tree (no bagging, no feature drop)
#   book_pruning        prune_error: training (the book's wording of M5 pruning)
# Run: texplore sweep experiments/texplore/mountain_car_study_model.yaml --jobs 2
#      texplore summarize results/mountain_car_study_model --episodes 4-10
name: mountain_car_study_model
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [60], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 10, seed: 522, output: results/mountain_car_study_model}
sweep:
  variants:
    - name: base
    - name: model_inputs_all
      set:
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {model_inputs: all}}}}
    - name: no_pruning
      set:
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {prune: false}}}}
    - name: absolute_next_state
      set: {agent.model.params.relative: false}
    - name: single_tree
      set: {agent.model.params.learner: m5_tree}
    # Pruning by the training error itself, as the book words §4.1.1, instead
    # of Quinlan's estimate for unseen cases (m5_tree's default).
    - name: book_pruning
      set:
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {prune_error: training}}}}
    - name: book_pruning_rollouts_1000
      set:
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {prune_error: training}}}}
        architecture.rollouts_per_step: 1000
