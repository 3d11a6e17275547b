# The simulated car served over ROS in real time at 10 Hz and learned with
# RTMBA (docs/ros.md; book Sec. 5.6): ros-serve runs the car on its own clock
# (100 ms per tick, the last action held) and publishes every tick; the
# agent acts on each state-reward it receives while it plans and learns in the
# background.
#   texplore ros-serve experiments/ros/vehicle_velocity.yaml
#   texplore ros-agent experiments/ros/vehicle_velocity.yaml
name: vehicle_velocity_ros
env: {name: vehicle_velocity, params: {targets: 2to5, realtime_period_ms: 100}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}
experiment: {trials: 1, episodes: 5, seed: 56, output: results/vehicle_velocity_ros}
ros: {timeout: 5, discount: 0.95, integer_states: false, max_steps: 100, action_rate_hz: 10}
