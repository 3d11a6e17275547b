# Book Fig. 6.10 (Section 6.2.2): where TEXPLORE-VANIR and a random agent use PRESS during
# 1000 steps on the continuing Light World without external reward: the cumulative count of
# PRESS on the key, on the lock (correctly: holding the key with the door locked; or not),
# on the open door and anywhere else, per step, averaged over the trials.
# The book: 30 trials: TEXPLORE-VANIR presses far more often than the random agent and mostly on objects, first the key, then the lock, then the door; the random agent presses mostly on arbitrary states.
# Every use of PRESS is recorded with its state (experiment.record_actions) in
# <run>/actions.csv; experiments/book/fig6_10_press_counts.py sorts them into the book's
# categories from the light sensors (the agent is on an object exactly when all four sensors
# of its colour read 10) and the KEY and LOCKED features.
# Agents as in fig6_8_light_world_accuracy.yaml (VANIR v = 1, n = 5 without the task reward;
# random actions on the same forest model), with its departures (sequential, deterministic,
# 100 UCT rollouts per step; the code's sensors).
# Here: the book's 30 trials x 1000 steps.
# Run: texplore reproduce 6.10 --jobs 2
#      python3 experiments/book/fig6_10_press_counts.py results/fig6_10_light_world_press
name: fig6_10_light_world_press
description: "Fig. 6.10: where VANIR and a random agent PRESS on Light World"
env: {name: light_world, params: {sensors: code}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 1, n: 5, u: 0, task_reward: replace}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 1, max_steps: 1000, seed: 610, record_actions: [PRESS], output: results/fig6_10_light_world_press}
plot:
  window: 1
  title: "Light World without reward: PRESS actions (book Fig. 6.10)"
  book_figure: "6.10"
  book_result: "30 trials: TEXPLORE-VANIR presses far more often than the random agent and mostly on objects, first the key, then the lock, then the door; the random agent presses mostly on arbitrary states."
sweep:
  variants:
    - name: texplore-vanir
    - name: random
      set: {agent.explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}, architecture.rollouts_per_step: 1}
