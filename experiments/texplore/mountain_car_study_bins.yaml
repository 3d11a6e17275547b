# Issue 14 item 1, second round: the value discretization was the one change
# of mountain_car_study.yaml that moved Continuous TEXPLORE on Mountain Car
# (episodes 4-10: 20 bins -90.5, 40 bins -70.3, 10 bins -104.0; docs/results.md).
# The same settings, 30 trials x 10 episodes, finer grids, and the finest with
# three times the rollouts; then the best grid with longer rollouts (depth 200
# alone gave -75.6 against -90.5 at 20 bins). The optimum: -47.97 per episode.
name: mountain_car_study_bins
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [40], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 10, seed: 522, output: results/mountain_car_study_bins}
sweep:
  variants:
    - name: nbins_60
      set: {agent.planner.params.nbins: [60]}
    - name: nbins_100
      set: {agent.planner.params.nbins: [100]}
    - name: nbins_60_rollouts_300
      set: {agent.planner.params.nbins: [60], architecture.rollouts_per_step: 300}
    - name: nbins_60_depth_200
      set: {agent.planner.params.nbins: [60], agent.planner.params.max_depth: 200}
    - name: nbins_60_depth_400
      set: {agent.planner.params.nbins: [60], agent.planner.params.max_depth: 400}
