# The ROS interface on Two Room (docs/ros.md): the same file runs in one
# process (texplore run), or split into an environment node and an agent node
# over the book's rl_msgs topics, in two terminals:
#   texplore ros-serve experiments/ros/two_rooms.yaml
#   texplore ros-agent experiments/ros/two_rooms.yaml
# In deterministic mode all three give the same episode returns.
name: two_rooms_ros
env: {name: two_rooms, params: {stochastic: true, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 1, episodes: 5, seed: 618, output: results/two_rooms_ros}
# ros_env's parameters for 'texplore ros-agent': what the description message
# does not carry (ros-serve prints them at start).
ros: {timeout: 10, discount: 0.99, integer_states: true, max_steps: 1000}
