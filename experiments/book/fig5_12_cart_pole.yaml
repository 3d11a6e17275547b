# Book Fig. 5.12 (Section 5.2.2): average reward per episode on Cart-Pole,
# Continuous and Discrete TEXPLORE against R-MAX, Fitted R-MAX, tabular
# Q-learning and tile-coded Q-learning; no seeds; the discrete methods on 10
# values per feature. The book: 30 trials, 100 episodes; Continuous TEXPLORE
# quickly approaches 1000 steps of balancing and is significantly better than
# the others from episode 30 on (p < 0.0005); Discrete TEXPLORE learns quickly
# but not a model accurate enough to balance for 1000 steps; the other methods
# explore too long to learn within 100 episodes.
# TEXPLORE's settings are experiments/texplore/cart_pole_100.yaml's (lazy M5
# trees, split_recheck 0.1, so that 100 episodes stay cheap; UCT max_depth 50 and
# 10 value bins). Not given by the book, chosen here: R-MAX's m = 10; Fitted
# R-MAX's kernel width 0.05 of each feature's range with known mass 1, planned by
# the same UCT as Continuous TEXPLORE; Q-learning alpha 0.3, epsilon-greedy 0.1,
# Q initialised to 0 (the table on 10^4 cells; the tiles 8 tilings of 8^4).
# Here: the book's 100 episodes; the book's 30 trials for the baselines, 10
# for the two TEXPLORE runs (each Continuous TEXPLORE trial costs about 200 s of
# CPU, so 30 take 50 minutes with --jobs 2 on their own: that run is
# experiments/texplore/cart_pole_100.yaml, recorded in docs/results.md).
# Run: texplore reproduce 5.12 --jobs 2
name: fig5_12_cart_pole
description: "Fig. 5.12: Cart-Pole, Continuous/Discrete TEXPLORE vs R-MAX, Fitted R-MAX, tabular and tile-coded Q"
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
experiment: {trials: 30, episodes: 100, seed: 5210, output: results/fig5_12_cart_pole}
plot:
  window: 5
  title: "Cart-Pole (book Fig. 5.12)"
  book_figure: "5.12"
  book_result: "30 trials, 100 episodes: Continuous TEXPLORE quickly approaches 1000 steps of balancing, significantly better than the others from episode 30 on (p < 0.0005); Discrete TEXPLORE learns quickly but does not reach 1000; the others do not learn within 100 episodes."
sweep:
  variants:
    - name: continuous-texplore
      set: {experiment.trials: 10}
    - name: discrete-texplore
      set:
        env: {name: discretized_env, params: {env: cart_pole, nbins: [10]}}
        agent.model.params.learner:
          name: random_forest
          params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: c45_tree, params: {split_recheck: 0.1}}}
        experiment.trials: 10
    - name: rmax
      set:
        env: {name: discretized_env, params: {env: cart_pole, nbins: [10]}}
        agent.model: {name: tabular_model, params: {known_count: 10, optimistic: true}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
    - name: fitted-rmax
      set:
        agent.model: {name: fitted_r_max, params: {bandwidth: 0.05, known_mass: 1}}
    - name: q-learning
      set:
        env: {name: discretized_env, params: {env: cart_pole, nbins: [10]}}
        agent.model: null_model
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0]}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
        architecture.rollouts_per_step: 1
    - name: q-learning-tiles
      set:
        agent.model: null_model
        agent.planner: {name: q_learning, params: {representation: tiles, tilings: 8, tiles: [8], alpha: 0.3}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
        architecture.rollouts_per_step: 1
