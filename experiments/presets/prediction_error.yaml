# Preset: the book's "Prediction Error" comparison for TEXPLORE-VANIR (Sec. 6.2.2, after R-IAC,
# Baranes and Oudeyer 2009): the state space cut into 16 random regions at the start, and
# every simulated step from a state earns its region's prediction error (the model's mean error over its last window),
# in place of the task reward, on TEXPLORE's random forest model. The agent block is the
# preset; copy it into an experiment of your own. The env and experiment around it are
# Sec. 6.2.2's continuing Light World without external reward, scaled down (the book: 30
# trials x 1000 steps, scored by the model's accuracy; experiments/book/fig6_8_light_world_accuracy.yaml).
name: prediction_error
description: "Prediction Error (R-IAC-like random regions) on TEXPLORE's forest, continuing Light World"
env: light_world
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: region_curiosity, params: {reward: prediction_error, regions: 16, window: 10, scale: 1, task_reward: replace}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 2, episodes: 1, max_steps: 200, seed: 622, output: results/presets/prediction_error}
