# Does the model keep up in real time as experience grows? Cart-Pole's
# Continuous TEXPLORE (the settings of experiments/texplore/cart_pole_100.yaml)
# in RTMBA at 100 Hz, one planning thread, with the book's exact M5 trees and
# with lazy ones (split_recheck 0.1). episodes.csv's model_lag_max_ms is the
# longest an experience waited until a model trained on it was in use;
# model_updates against steps shows how many experiences each update took
# (docs/performance.md). Run it on an otherwise idle machine, one run at a
# time (--jobs 1): it measures real time.
name: cart_pole_rtmba_100hz
env: cart_pole
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 50, nbins: [10]}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 100, planning_threads: 1}
experiment: {trials: 1, episodes: 30, seed: 5210, output: results/cart_pole_rtmba_100hz}
sweep:
  variants:
    - name: exact
    - name: lazy
      set:
        agent.model.params.learner.params.tree: {name: m5_tree, params: {split_recheck: 0.1}}
