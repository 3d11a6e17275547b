# Issue 14 item 1, the best planner settings on the true dynamics combined:
# mountain_car_study_rollouts.yaml (60 bins, 1000 rollouts per step: -59.6
# over episodes 4-10 on the learned model) with rollouts of 200 steps (on
# the true dynamics depth 200 helped at 100 rollouts: -54.3 against -56.0).
# The study's 30 trial seeds.
# Run: texplore run experiments/texplore/mountain_car_study_rollouts_depth.yaml --jobs 2
#      texplore summarize results/mountain_car_study_rollouts_depth --episodes 4-10
name: mountain_car_study_rollouts_depth
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 200, nbins: [60], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 1000}
experiment: {trials: 30, episodes: 10, seed: 522, output: results/mountain_car_study_rollouts_depth}
