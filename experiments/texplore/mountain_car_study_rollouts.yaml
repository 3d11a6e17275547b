# Issue 14 item 1, third round, the learned model's side: on the true
# dynamics (mountain_car_true_model.yaml) UCT on 60 bins reaches -52.2 over
# episodes 4-10 with 1000 rollouts per step (-56.0 with 100); here the same
# planner on the learned M5 forest, with the study's 30 trial seeds, so the
# remaining gap is the model learner's.
# Run: texplore run experiments/texplore/mountain_car_study_rollouts.yaml --jobs 2
#      texplore summarize results/mountain_car_study_rollouts --episodes 4-10
name: mountain_car_study_rollouts
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [60], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 1000}
experiment: {trials: 30, episodes: 10, seed: 522, output: results/mountain_car_study_rollouts}
