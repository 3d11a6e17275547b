# Beyond the book: TEXPLORE-LEO on Sensor Goal (book Fig. 6.15's settings)
# with its strategies' start weight moved to the returns the domain can give.
# Alg. 6.3 starts every weight at 1.0, the top of Eq. 26's [0, 1]; on Sensor
# Goal (rewards -1 and +2, gamma 0.99) J-hat is (J + 100) / 300, about 0.31
# for an episode that reaches the goal in ten steps and never above 0.34, so
# every update of Eq. 24 lowers a weight, the followed strategies' most
# (docs/results.md, Fig. 6.15). 'start-0.3' starts them at about that best
# J-hat; 'task-and-vanir' keeps the start at 1.0 and drops the 2n feature
# strategies (feature_strategies: false), the other way to see whether they
# are what holds LEO back. 'book' is fig6_15's LEO run, the same seed.
# 10 trials x 10 episodes (fig6_15's LEO was recorded at 10 x 10).
# Run: texplore run experiments/texplore/leo_start_weight_sensor_goal.yaml --jobs 2
#      texplore summarize results/leo_start_weight_sensor_goal --episodes 1-10 --against book
name: leo_start_weight_sensor_goal
description: "LEO's start weight and feature strategies, Sensor Goal"
env: sensor_goal
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: leo
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100, objective_rollouts: shared}
experiment: {trials: 10, episodes: 10, seed: 615, output: results/leo_start_weight_sensor_goal}
plot:
  window: 2
  title: "Sensor Goal: LEO's start weight and strategies"
sweep:
  variants:
    - name: book
    - name: start-0.3
      set: {agent.explorer: {name: leo, params: {initial_weight: 0.3}}}
    - name: task-and-vanir
      set: {agent.explorer: {name: leo, params: {feature_strategies: false}}}
