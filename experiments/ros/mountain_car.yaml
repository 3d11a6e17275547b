# The ROS interface on Mountain Car (docs/ros.md), as two_rooms.yaml. The
# interface sends states as float32, so the agent sees the car's continuous
# state rounded to float32; the file uses the book's discretized domain
# (Sec. 5.2.2, 50 values per feature) whose bin indices float32 holds exactly.
name: mountain_car_ros
env: {name: discretized_env, params: {env: {name: mountain_car, params: {stochastic: false}}, nbins: [50]}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [50], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 1, episodes: 3, seed: 522, output: results/mountain_car_ros}
ros: {timeout: 10, discount: 0.99, integer_states: true, max_steps: 1000}
