# Issue 14 item 2's open cause, the model's side: on Cart-Pole's true
# dynamics cart_pole.yaml's UCT balances 992 steps over episodes 11-20
# (cart_pole_true_model.yaml), the learned agent about 800 (cart_pole_100.yaml),
# so the learned model limits it. One change per row to the learned model,
# lazy trees (split_recheck 0.1, as cart_pole_100.yaml), cart_pole.yaml's 10
# trial seeds, 20 episodes.
# Run: texplore sweep experiments/texplore/cart_pole_model_study.yaml --jobs 2
#      texplore summarize results/cart_pole_model_study --episodes 11-20
name: cart_pole_model_study
env: cart_pole
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1}}}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 50, nbins: [10]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 20, seed: 5210, output: results/cart_pole_model_study}
sweep:
  variants:
    - name: base
    # Failure when the predicted probability is >= 0.5 instead of a draw
    # from the M5 regression on the 0/1 flag.
    - name: terminal_threshold
      set: {agent.model.params.terminal_mode: threshold}
    # One M5 tree per feature: no draw of a forest member at every simulated step.
    - name: single_tree
      set: {agent.model.params.learner: {name: m5_tree, params: {split_recheck: 0.1}}}
    # M5 pruning by the training error itself, as the book words §4.1.1
    # (m5_tree's default is Quinlan's estimate; docs/results.md, Mountain Car).
    - name: book_pruning
      set: {agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1, prune_error: training}}}}}
