# Mountain Car as experiments/texplore/mountain_car.yaml, but with the
# planner settings of the first run, for the comparison in docs/results.md.
name: mountain_car_texplore_depth_zero
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  # The first run's settings (docs/results.md): the book's 0 at max_depth
  # (Alg. A.2 line 26), reset_count 2 and a running-average learning rate.
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], reset_count: 2, alpha_pseudo_count: 1}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 10, seed: 522, output: results/mountain_car_texplore_depth_zero}
sweep:
  variants:
    - name: continuous
    - name: discrete
      set:
        env: {name: discretized_env, params: {env: mountain_car, nbins: [50]}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
        agent.planner.params.nbins: [50]
