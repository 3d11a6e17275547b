# Preset: TEXPLORE-VANIR "VARIANCE only" (book Sec. 6.3.2's static comparison, (v, n, u) = (5, 0, 0),
# task reward kept): the agent block is the preset; copy it into an experiment of your own.
# The env and experiment around it are Sec. 6.3.2's episodic Light World task, scaled down
# to check and run in minutes (the book: 30 trials, 200 episodes).
name: vanir_variance_only
description: "TEXPLORE-VANIR VARIANCE only (v = 5, n = 0, u = 0) on the episodic Light World"
env: {name: light_world, params: {variant: episodic}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 5, n: 0, u: 0, task_reward: add}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 2, episodes: 20, seed: 632, output: results/presets/vanir_variance_only}
