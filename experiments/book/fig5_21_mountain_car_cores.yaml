# Book Fig. 5.21 (Section 5.4.2): Mountain Car at 25 Hz, RTMBA on one core
# against RTMBA on several (each of its threads on a core of its own), and
# the sequential architecture with UCT given unlimited time for its model
# update and then 0.04 s of planning (RTMBA's time per step), one thread.
# The book: a machine with four cores, 30 trials, 4-episode window; the
# multi-core RTMBA gets significantly more reward than the one-core RTMBA on
# every episode (p < 0.005) and more than the sequential method on episodes
# 3-14 (p < 0.01), although the sequential method's model updates are free.
# Here: the agent and domain of Fig. 5.19's file (both features discretized
# into 100 values, a forest of 5 C4.5 trees, the one goal seed), one
# planning thread as the book's three threads (act, model, planning);
# architecture.cpus confines a trial to its cores: 2 (this machine's all)
# for multi-core, 1 for one core and for the sequential method. 10 trials x
# 20 episodes, 26 minutes here (docs/results.md has the run): each
# multi-core trial needs the machine to itself, so run with --jobs 1 on an
# otherwise idle machine.
# Beyond the book: rtmba-2-cores-2-planners gives the second core a second
# planning thread, since here the model thread's incremental updates need
# little of a core (docs/results.md).
# Run: texplore reproduce 5.21 --jobs 1
name: fig5_21_mountain_car_cores
description: "Fig. 5.21: Mountain Car (100 x 100) at 25 Hz, RTMBA on one core vs two, sequential UCT"
env: {name: discretized_env, params: {env: mountain_car, nbins: [100]}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [0], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 25, planning_threads: 1, cpus: 2}
experiment: {trials: 10, episodes: 20, seed: 521, output: results/fig5_21_mountain_car_cores}
plot:
  window: 4
  title: "Mountain Car at 25 Hz: RTMBA on one core vs two, sequential UCT (book Fig. 5.21)"
  book_figure: "5.21"
  book_result: "30 trials: RTMBA on several cores beats RTMBA on one core on every episode (p < 0.005) and the sequential method (unlimited model-update time, then 0.04 s of UCT) on episodes 3-14 (p < 0.01)."
sweep:
  variants:
    - name: rtmba-2-cores
    - name: rtmba-1-core
      set: {architecture.cpus: 1}
    - name: sequential-uct
      set:
        architecture: {type: sequential, deterministic: false, planning_time: 0.04, cpus: 1}
    - name: rtmba-2-cores-2-planners
      set: {architecture.planning_threads: 2}
