# The 3-trial probe of docs/results.md: with the depth limit bootstrapped from
# max_a Q, do the UCT reset/learning-rate settings or a tenfold rollout budget
# matter? Mountain Car as experiments/texplore/mountain_car.yaml (continuous).
name: mountain_car_planner_probe
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], reset_count: 2, alpha_pseudo_count: 1}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 8, seed: 522, output: results/mountain_car_planner_probe}
sweep:
  variants:
    - name: depth_zero
    - name: max_q
      set: {agent.planner.params.max_depth_value: max_q}
    - name: max_q_defaults
      set: {agent.planner.params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
    - name: max_q_1000_rollouts
      set: {agent.planner.params.max_depth_value: max_q, architecture.rollouts_per_step: 1000}
