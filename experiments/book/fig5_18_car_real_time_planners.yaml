# Book Fig. 5.18 (Section 5.4): the car's velocity control at 10 Hz in real
# time, RTMBA against the other real-time architectures: RTDP, parallel
# value iteration and sequential value iteration on R-MAX's tabular model,
# Dyna-Q (N = 1000 simulated updates per step), and Q-learning with tile
# coding. The book: 50 trials, 1000 episodes; RTMBA is significantly better
# after episode 29 (p < 0.01) than RTDP, parallel VI and sequential VI, and
# than Dyna and Q-learning.
# Here: 10 trials x 10 episodes (an episode is 10 s of real time, so the 6
# methods take 6 x 10 x 10 x 10 s / 2 jobs = 50 minutes); the book's
# separation comes after episode 29, so this shows the start only.
# [CHOICE] The book gives no parameters for the comparison methods: the
# tabular model and the tables use 12 x 12 x 10 x 4 cells (the planner's
# nbins of fig5_1) and m = 5; Dyna and Q-learning use epsilon-greedy 0.1.
# Sequential VI runs in the sequential architecture, planning (to
# convergence, at most 10 s) before every action, as the book's does.
# Run (docs/results.md has the result, 42 minutes with --jobs 2):
#   texplore reproduce 5.18 --jobs 2
name: fig5_18_car_real_time_planners
description: "Fig. 5.18: car at 10 Hz, RTMBA vs RTDP, parallel VI, VI, Dyna, tile-coding Q"
env: {name: vehicle_velocity, params: {targets: random}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}
experiment: {trials: 10, episodes: 10, seed: 518, output: results/fig5_18_car_real_time_planners}
plot:
  window: 5
  title: "Car velocity control at 10 Hz: real-time architectures (book Fig. 5.18)"
  book_figure: "5.18"
  book_result: "50 trials, 1000 episodes: RTMBA is significantly better after episode 29 (p < 0.01) than RTDP, parallel and sequential value iteration, Dyna and Q-learning."
sweep:
  variants:
    - name: rtmba
    - name: rtdp
      set:
        agent.history: 0
        agent.model: {name: tabular_model, params: {known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: rtdp, params: {nbins: [12, 12, 10, 4]}}
    - name: parallel-vi
      set:
        agent.history: 0
        agent.model: {name: tabular_model, params: {known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: value_iteration, params: {mode: parallel, epsilon: 0.01, nbins: [12, 12, 10, 4]}}
    - name: sequential-vi
      set:
        agent.history: 0
        architecture.type: sequential
        architecture.planning_time: 10
        agent.model: {name: tabular_model, params: {known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.01, nbins: [12, 12, 10, 4]}}
    - name: dyna
      set:
        agent.history: 0
        agent.model: {name: tabular_model, params: {optimistic: false, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: q_learning, params: {nbins: [12, 12, 10, 4], dyna_updates: 1000}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
    - name: q-learning-tiles
      set:
        agent.history: 0
        agent.model: null_model
        agent.planner: {name: q_learning, params: {representation: tiles, tilings: 8, tiles: [8], alpha: 0.5}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
