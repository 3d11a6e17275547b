# Act latency of RTMBA at 100 Hz while the TEXPLORE model learns (docs/performance.md).
name: mountain_car_rtmba_100hz
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20]}}
architecture: {type: rtmba, deterministic: false, action_rate_hz: 100, planning_threads: 1}
experiment: {trials: 1, episodes: 4, seed: 1, output: results/mountain_car_rtmba_100hz}
