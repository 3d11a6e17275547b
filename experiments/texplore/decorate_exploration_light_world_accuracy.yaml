# Beyond the book (its Section 8.4.2 proposes it): does DECORATE's
# disagreement guide exploration to a more accurate model than the random
# forest's? VANIR's variance reward (v = 5, added to the task reward, as in
# decorate_exploration_light_world.yaml) planned on a DECORATE committee of
# C4.5 trees or on TEXPLORE's random forest, on the continuing Light World
# (Section 6.2.2), and each agent's model scored against the domain's true
# model as it learns (Fig. 6.8's measure: the mean variational distance to
# the true next-state distribution over 1000 state-actions drawn per trial,
# the same for every run), every 100 steps of 1000. Two controls learn the
# same models from random actions.
# 10 trials x 1000 steps; 20 UCT rollouts per step, not the book's 100
# [CHOICE: what fitted one session beside other runs; the sweep costs about
# 18 CPU-minutes at 20, 47 s of CPU per DECORATE trial and 23 s per forest
# trial with VANIR, and about five times that at 100].
# Run: texplore sweep experiments/texplore/decorate_exploration_light_world_accuracy.yaml --jobs 2
#      then results/decorate_exploration_light_world_accuracy/<run>/model_accuracy.csv
name: decorate_exploration_light_world_accuracy
description: "VANIR variance reward on a random forest vs a DECORATE committee: model accuracy on Light World"
env: light_world
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 5, n: 0, u: 0, task_reward: add}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 20}
experiment:
  trials: 10
  episodes: 1
  max_steps: 1000
  seed: 844
  model_accuracy: {every: 100, samples: 1000}
  output: results/decorate_exploration_light_world_accuracy
plot:
  window: 1
  title: "VANIR variance reward: random forest vs DECORATE, model accuracy (Light World)"
sweep:
  variants:
    - name: random-forest
    - name: decorate
      set: {agent.model.params.learner: {name: decorate, params: {members: 5, member: c45_tree}}}
    # Controls: the same two models learning from random actions, which
    # separates how well each model class learns from where it explores.
    - name: random-forest-random-actions
      set: {agent.explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}}
    - name: decorate-random-actions
      set:
        agent.model.params.learner: {name: decorate, params: {members: 5, member: c45_tree}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}
