# Preset: R-MAX-style rewards on TEXPLORE's model (book Sec. 6.2.2's fourth comparison): a
# terminal reward of R_max (10, Light World's largest reward) for every simulated step from a
# state-action the random forest model has fewer than m = 10 training examples of, in place
# of the task reward; m is not given for it in the book [CHOICE: R-MAX's m of Sec. 6.4]. The
# agent block is the preset. The env and experiment around it are Sec. 6.2.2's continuing
# Light World without external reward, scaled down (the book: 30 trials x 1000 steps).
name: rmax_reward
description: "R-MAX-style reward (u = 10 while visits < m = 10, terminal) on TEXPLORE's forest, Light World"
env: light_world
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: replace}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 2, episodes: 1, max_steps: 200, seed: 623, output: results/presets/rmax_reward}
