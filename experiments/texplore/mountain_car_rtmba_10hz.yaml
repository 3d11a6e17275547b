# Issue 14 item 1's real-time half: Continuous TEXPLORE on Mountain Car in
# RTMBA at 10 Hz, real time (the env runs at 10 steps per second whatever
# the agent does; one planning thread), with mountain_car.yaml's agent.
# Target: within 15% of the optimum (-47.97) from episode 4, i.e. >= -55.2.
# 10 trials x 10 episodes, about 15 minutes with --jobs 2 on 2 cores; real
# time, so not repeatable step for step, and --jobs 1 gives each trial the
# cores it would have on its own.
# Run: texplore run experiments/texplore/mountain_car_rtmba_10hz.yaml --jobs 2
#      texplore summarize results/mountain_car_rtmba_10hz --episodes 4-10
name: mountain_car_rtmba_10hz
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}
experiment: {trials: 10, episodes: 10, seed: 522, output: results/mountain_car_rtmba_10hz}
