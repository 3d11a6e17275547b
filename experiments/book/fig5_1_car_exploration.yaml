# Book Fig. 5.1 (Section 5.1.1): average reward per episode on the simulated car's
# velocity control task (random start and target velocities), the exploration methods on
# TEXPLORE's model, RTMBA in real time at 10 Hz: TEXPLORE (greedy), epsilon-greedy (0.1),
# Boltzmann (tau = 0.2), VARIANCE-BONUS (v = 1 and v = 10), Bayesian-DP-like and
# BOSS-like; k = 2 (history), forests of 5 M5 regression trees (w = 0.6, f = 0.2), lambda 0.05.
# The book: 50 trials, 1000 episodes, 5-episode sliding window; greedy, epsilon-greedy,
# Boltzmann and Bayesian-DP-like are not significantly different from each other, and
# all four get significantly more reward than VARIANCE-BONUS (v = 1, 10) and BOSS-like
# after episode 24 (p < 0.001).
# Here: 10 trials x 10 episodes, what fits in an hour with --jobs 2: an episode is 10 s of
# real time, so 7 methods x 10 trials x 10 episodes take 58 minutes (the book's 50 x 1000
# would take 40 days). The book's separation comes after episode 24: this file shows the
# start of the curves only; raise --episodes for more.
# Run it on an otherwise idle machine: a real-time agent plans less when the cores are busy.
# Run: texplore reproduce 5.1 --jobs 2
name: fig5_1_car_exploration
description: "Fig. 5.1: car velocity control at 10 Hz, the exploration methods on TEXPLORE's model"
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
experiment: {trials: 10, episodes: 10, seed: 51, output: results/fig5_1_car_exploration}
plot:
  window: 5
  title: "Car velocity control, exploration methods at 10 Hz (book Fig. 5.1)"
  book_figure: "5.1"
  book_result: "50 trials, 1000 episodes: greedy, epsilon-greedy, Boltzmann and Bayesian-DP-like are not significantly different; all four beat VARIANCE-BONUS (v = 1, 10) and BOSS-like after episode 24 (p < 0.001)."
sweep:
  variants:
    - name: texplore
    - name: epsilon-greedy
      set: {agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}}
    - name: boltzmann
      set: {agent.explorer: {name: boltzmann, params: {tau: 0.2}}}
    - name: variance-bonus-v1
      set: {agent.explorer: {name: variance_bonus, params: {v: 1}}}
    - name: variance-bonus-v10
      set: {agent.explorer: {name: variance_bonus, params: {v: 10}}}
    - name: bayesian-dp-like
      set: {agent.explorer: bayesian_dp_like}
    - name: boss-like
      set: {agent.explorer: boss_like}
