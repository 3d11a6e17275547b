# Book Sec. 5.2.2 (Fig. 5.12) at the book's length: Cart-Pole, Continuous
# TEXPLORE (M5 regression forest), 30 trials x 100 episodes. The settings are
# those of cart_pole.yaml (the book's lambda 0.05, m = 5 trees, w = 0.6,
# f = 0.2, no seeds, 50 Hz; not given by the book: 10 bins per feature,
# max_depth 50, 100 rollouts per step, deterministic mode) except one: the
# forest's M5 trees re-check a node's split only once its examples grew by
# 10% (split_recheck 0.1, docs/architecture.md "Incremental trees"), so an
# update stays cheap as the trial's up to 100,000 examples accumulate. With
# the exact tree (cart_pole.yaml) a trial's cost grows with the square of its
# length. Target (issue 14): mean steps balanced over episodes 51-100 >= 950.
name: cart_pole_texplore_100
env: cart_pole
agent:
  model:
    name: texplore_model
    params:
      learner:
        name: random_forest
        params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1}}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 50, nbins: [10]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 100, seed: 5210, output: results/cart_pole_texplore_100}
plot:
  window: 5
  title: "Cart-Pole, 100 episodes: Continuous TEXPLORE with lazy M5 trees (book Fig. 5.12)"
  book_figure: "5.12"
  book_result: "30 trials: continuous TEXPLORE quickly approaches 1000 steps of balancing, significantly better than the rest from episode 30 on."
