# Book Sec. 5.6 (Fig. 5.26, Table B.7): velocity control from 2 to 5 m/s with
# the brake's actuator lag, TEXPLORE with k = 2 past actions, in real time at
# 10 Hz. The book ran it on the physical car (5 trials): every trial learned
# the task within 11 episodes, 4 of 5 within 7. Here the simulated car of
# docs/domains/vehicle_velocity.md runs on its own wall clock (the env's real-time mode, 100 ms
# per step, the last action held), so the agent acts at 10 Hz whether or not
# it has finished thinking: RTMBA (Alg. A.1) plans and learns in the
# background. Book settings: lambda 0.05, m = 5 trees, w = 0.6, f = 0.2, k = 2,
# no seeds, gamma 0.95. UCT's value discretization is the code's for a fixed
# target pair (DES-VEL 12, CURR-VEL 120, brake 10, throttle 4;
# docs/domains/vehicle_velocity.md).
name: vehicle_velocity_2to5
env: {name: vehicle_velocity, params: {targets: 2to5}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}
experiment: {trials: 10, episodes: 20, seed: 56, output: results/vehicle_velocity_2to5}
plot:
  window: 1
  title: "Vehicle velocity 2 -> 5 m/s, real time at 10 Hz (book Sec. 5.6)"
  book_figure: "5.26"
  book_result: "physical car, 5 trials: every trial learned the task within 11 episodes (under 2 minutes of driving), 4 of 5 within 7."
