# Issue 14 item 1, third round: the planner alone. The study so far put the
# gap to the optimum on UCT's value grid (60 bins: -65.2 over episodes 4-10,
# the target -52.8); this plans with the same UCT settings on Mountain Car's
# true dynamics (the study plugin mountain_car_dynamics: a perfect model from
# the first step), so whatever gap remains is the planner's, not the learned
# model's. Same 30 trial seeds and settings as mountain_car_study_bins.yaml.
# Run:
#   texplore sweep experiments/texplore/mountain_car_true_model.yaml --jobs 2 \
#     --plugin-path build/lib/texplore/study-plugins
#   texplore summarize results/mountain_car_true_model --episodes 4-10
name: mountain_car_true_model
env: mountain_car
agent:
  model: mountain_car_dynamics
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 10, seed: 522, output: results/mountain_car_true_model}
sweep:
  variants:
    - name: nbins_20
    - name: nbins_60
      set: {agent.planner.params.nbins: [60]}
    - name: nbins_100
      set: {agent.planner.params.nbins: [100]}
    - name: nbins_60_rollouts_1000
      set: {agent.planner.params.nbins: [60], architecture.rollouts_per_step: 1000}
    - name: nbins_60_depth_200
      set: {agent.planner.params.nbins: [60], agent.planner.params.max_depth: 200}
