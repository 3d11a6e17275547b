# Book Figs. 5.19-5.20 (Section 5.4.2): Mountain Car, both features
# discretized into 100 values, TEXPLORE's model (here a C4.5 forest on the
# discretized domain) in five architectures: sequential with value
# iteration to convergence between steps, sequential with 0.1 s of UCT
# rollouts between steps, and RTMBA at 10, 25 and 100 Hz; one seed of the car
# reaching the goal. The environment waits for each sequential method's
# action. The book: 30 trials, 1000 episodes; the sequential methods are
# slightly more sample-efficient, but take 1541 s (VI) and 142 s (UCT) to
# finish their first episode, against under 20 s for all three RTMBA runs.
# Here the first-episode times are what this file measures
# (`wall_time_s` of episode 1 in episodes.csv); real time, so each trial
# should have its cores: run with --jobs 1 for timing-faithful numbers.
# Recorded in docs/results.md: 10 trials; sequential VI for its first episode
# only (1.7 s per step here, about two hours per trial for 20 episodes), the
# other runs for 20 episodes (the book's 1000 do not fit this machine).
# [CHOICE] The book gives neither the forest's tree type on the discretized
# domain (C4.5 here, as Discrete TEXPLORE of Fig. 5.10) nor VI's tolerance
# (epsilon 0.01 here); UCT on the 100 x 100 cells (nbins 0 on the integer
# features), max_depth 100 bootstrapped from max_a Q as mountain_car.yaml.
# The model-free comparisons of the book's Figs. 5.19-5.20: tabular
# Q-learning and Dyna-Q (N = 1000 simulated updates per step) act as fast as
# they can (deterministic sequential runs, whose wall time is still real),
# RT-Dyna in RTMBA at 100 Hz, updating until each step's deadline (more
# updates between actions than Dyna's 1000).
# [CHOICE] The book gives no parameters for them: one table cell per
# discretized value (100 x 100 x 3 actions), epsilon-greedy 0.1, alpha 0.3,
# Q initialised to 0 (optimistic against the -1 per step), Dyna's model
# R-MAX's tabular one without optimism; RT-Dyna's 100 Hz is ours.
# Run: texplore sweep experiments/book/fig5_19_mountain_car_architectures.yaml --episodes 1 --jobs 1
name: fig5_19_mountain_car_architectures
description: "Figs. 5.19-5.20: Mountain Car (100 x 100), sequential VI / UCT and RTMBA at 10, 25, 100 Hz"
env: {name: discretized_env, params: {env: mountain_car, nbins: [100]}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [0], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: rtmba, deterministic: false, action_rate_hz: 10, planning_threads: 1}
experiment: {trials: 10, episodes: 50, seed: 519, output: results/fig5_19_mountain_car_architectures}
plot:
  window: 4
  title: "Mountain Car (100 x 100): sequential and real-time architectures (book Figs. 5.19-5.20)"
  book_figure: "5.19"
  book_result: "30 trials: sequential VI and UCT slightly more sample-efficient than RTMBA; first episode done after 1541 s (VI), 142 s (UCT), under 20 s (RTMBA at 10, 25, 100 Hz)."
sweep:
  variants:
    - name: sequential-vi
      set:
        architecture: {type: sequential, deterministic: false, planning_time: 3600}
        agent.planner: {name: value_iteration, params: {epsilon: 0.01, nbins: [0]}}
    - name: sequential-uct
      set:
        architecture: {type: sequential, deterministic: false, planning_time: 0.1}
    - name: rtmba-10hz
    - name: rtmba-25hz
      set: {architecture.action_rate_hz: 25}
    - name: rtmba-100hz
      set: {architecture.action_rate_hz: 100}
    - name: q-learning
      set:
        architecture: {type: sequential, deterministic: true}
        agent.model: null_model
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0]}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
    - name: dyna
      set:
        architecture: {type: sequential, deterministic: true}
        agent.model: {name: tabular_model, params: {optimistic: false, nbins: [0]}}
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0], dyna_updates: 1000}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
    - name: rt-dyna
      set:
        architecture.action_rate_hz: 100
        agent.model: {name: tabular_model, params: {optimistic: false, nbins: [0]}}
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0], dyna_updates: 1000}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
