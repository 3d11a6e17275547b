# Book Fig. 5.10 (Section 5.2.2): average reward per episode on Mountain Car,
# Continuous and Discrete TEXPLORE against R-MAX, Fitted R-MAX, tabular
# Q-learning and tile-coded Q-learning. Book settings: the discrete methods on
# 50 values per feature, every method given the one seed of the car reaching
# the goal (the env's default). The book: 30 trials; continuous TEXPLORE learns fastest
# (significantly more reward over the first 8 episodes, p < 0.0005) and is
# near-optimal after about 3 episodes; for each method the continuous version
# beats the discrete one.
# TEXPLORE's settings are experiments/texplore/mountain_car.yaml's (docs/results.md
# says why max_depth 100, 20 value bins and the max_q bootstrap). Not given by the
# book, chosen here: R-MAX's m = 10 (as on Taxi); Fitted R-MAX's kernel width
# 0.05 of each feature's range with known mass 1, planned by the same UCT as
# Continuous TEXPLORE; Q-learning alpha 0.3, epsilon-greedy 0.1, Q initialised
# to 0 (the table on 50 x 50 cells; the tiles 8 tilings of 8 x 8).
# Here: 30 trials (the book's). Episodes per run as the method's cost allows in
# the hour with --jobs 2 (set per variant below); the model-free runs get more,
# since they need hundreds of episodes to learn anything.
# Run: texplore reproduce 5.10 --jobs 2
name: fig5_10_mountain_car
description: "Fig. 5.10: Mountain Car, Continuous/Discrete TEXPLORE vs R-MAX, Fitted R-MAX, tabular and tile-coded Q"
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 30, seed: 510, output: results/fig5_10_mountain_car}
plot:
  window: 1
  title: "Mountain Car (book Fig. 5.10)"
  book_figure: "5.10"
  book_result: "30 trials: Continuous TEXPLORE learns fastest, significantly more reward over the first 8 episodes (p < 0.0005), near-optimal after about 3 episodes; every continuous method beats its discrete version."
sweep:
  variants:
    - name: continuous-texplore
    # M5 pruned by the training error, as the book words §4.1.1 (m5_tree's
    # default is Quinlan's estimate; docs/results.md's Mountain Car study).
    - name: continuous-texplore-book-pruning
      set:
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {prune_error: training}}}}
    - name: discrete-texplore
      set:
        env: {name: discretized_env, params: {env: mountain_car, nbins: [50]}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
        agent.planner.params.nbins: [50]
    - name: rmax
      set:
        env: {name: discretized_env, params: {env: mountain_car, nbins: [50]}}
        agent.model: {name: tabular_model, params: {known_count: 10, optimistic: true}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
    - name: fitted-rmax
      set:
        agent.model: {name: fitted_r_max, params: {bandwidth: 0.05, known_mass: 1}}
    - name: q-learning
      set:
        env: {name: discretized_env, params: {env: mountain_car, nbins: [50]}}
        agent.model: null_model
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0]}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
        architecture.rollouts_per_step: 1
        experiment.episodes: 1000
    - name: q-learning-tiles
      set:
        agent.model: null_model
        agent.planner: {name: q_learning, params: {representation: tiles, tilings: 8, tiles: [8], alpha: 0.3}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
        architecture.rollouts_per_step: 1
        experiment.episodes: 1000
