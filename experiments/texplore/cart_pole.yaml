# Book Sec. 5.2.2 (Fig. 5.12): Cart-Pole, Continuous TEXPLORE (M5 regression
# forest). The book: 30 trials x 100 episodes; continuous TEXPLORE quickly
# approaches 1000 steps of balancing (the episode limit) and is significantly
# better than the other methods from episode 30 on. Book settings: lambda
# 0.05, m = 5 trees, w = 0.6, f = 0.2, no seeds, 50 Hz (tau = 0.02 s).
# Not given by the book: UCT's value discretization (10 bins per feature, the
# book's discretization for its discrete methods), max_depth 50 (1 s of
# simulated time), 100 rollouts per step (deterministic mode). The run is cut
# to 20 episodes because every step adds a training example and the trees'
# incremental update costs O(examples) per step: a trial of 20 episodes takes
# about 10 minutes on one core (docs/results.md).
name: cart_pole_texplore
env: cart_pole
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 50, nbins: [10]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 20, seed: 5210, output: results/cart_pole_texplore}
plot:
  window: 1
  title: "Cart-Pole: Continuous TEXPLORE (book Fig. 5.12)"
  book_figure: "5.12"
  book_result: "30 trials: continuous TEXPLORE quickly approaches 1000 steps of balancing, significantly better than the rest from episode 30 on."
