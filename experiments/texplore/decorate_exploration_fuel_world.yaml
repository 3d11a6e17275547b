# Beyond the book (its Section 8.4.2 proposes it): VANIR's variance reward
# (VARIANCE only, v = 5, added to the task reward) planned on a DECORATE
# committee of C4.5 trees instead of TEXPLORE's random forest, on Fuel World
# (low variation, stochastic, the book's seeds). DECORATE's members are made
# to disagree off the data by construction, where the forest's disagree
# through bagging and dropped inputs; the question is whether that
# disagreement is the better guide to exploration here.
# 10 trials x 100 episodes (the settings of fig6_12's VARIANCE run).
# Run: texplore sweep experiments/texplore/decorate_exploration_fuel_world.yaml --jobs 2
#      texplore summarize results/decorate_exploration_fuel_world --episodes 1-100
name: decorate_exploration_fuel_world
description: "VANIR variance reward on a random forest vs a DECORATE committee, Fuel World"
env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 5, n: 0, u: 0, task_reward: add}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 100, seed: 842, output: results/decorate_exploration_fuel_world}
plot:
  window: 5
  title: "VANIR variance reward: random forest vs DECORATE (Fuel World)"
sweep:
  variants:
    - name: random-forest
    - name: decorate
      set: {agent.model.params.learner: {name: decorate, params: {members: 5, member: c45_tree}}}
