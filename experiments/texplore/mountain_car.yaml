# Book Sec. 5.2.2 (Fig. 5.10): Mountain Car, Continuous TEXPLORE (M5 regression
# forest) beside Discrete TEXPLORE (C4.5 forest on the domain discretized to 50
# values per feature). The book: 30 trials; continuous TEXPLORE is near-optimal
# after about 3 episodes. Book settings: lambda 0.05, w 0.6, f 0.2, m 5 trees,
# one goal seed. Not given by the book: UCT's nbins for the value function (20
# here), max_depth (100 here), the value at max_depth (see the planner line),
# rollouts per step (100 here, deterministic).
# The optimum compared against: build/bin/mountain_car_optimum (value
# iteration on a 400x400 grid of the true dynamics, the env's start
# distribution): -47.97 +- 0.35 per episode.
name: mountain_car_texplore
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  # The planner's defaults (the 2015 code's reset_count 10 and learning rate
  # 10 / (c + 10)) except: max_depth 100, nbins 20, and max_depth_value max_q
  # (the code's bootstrap from max_a Q at the depth limit). With the book's
  # Alg. A.2 line 26 (0 at the limit) every rollout that has not reached the
  # goal within 100 steps looks the same; with it (and reset_count 2, a
  # running average) the agent averaged -272.6 over episodes 3-10 on these 10
  # seeds (docs/results.md).
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 10, seed: 522, output: results/mountain_car_texplore}
sweep:
  variants:
    - name: continuous
    - name: discrete
      set:
        env: {name: discretized_env, params: {env: mountain_car, nbins: [50]}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
        agent.planner.params.nbins: [50]
