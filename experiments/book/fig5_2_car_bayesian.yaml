# Book Fig. 5.2 (Section 5.1.1): average reward per episode on the simulated
# car's velocity control (random start and target velocities), TEXPLORE
# against methods with other models: BOSS and Bayesian DP with a sparse
# Dirichlet prior over the discretized domain, R-MAX (tabular model) and
# Q-learning with tile coding.
# The book: 50 trials, 1000 episodes, 10 Hz real time, 5-episode sliding
# window; TEXPLORE accrues significantly more reward than all the others
# after episode 24 (p < 0.01). The book's fifth method, PILCO, is not here:
# no GP-policy agent exists in this framework yet.
# Here: deterministic mode (100 UCT rollouts per step; the book ran RTMBA in
# real time), 10 trials x 50 episodes, what fits in half an hour with
# --jobs 2 (the book's separation comes after episode 24, inside this range).
# TEXPLORE as in Fig. 5.13's file (k = 2, forests of 5 M5 trees with lazy
# updates, w = 0.6, f = 0.2, lambda 0.05, UCT on 12 x 120 x 10 x 4 value
# cells) and with its seeds, so texplore_k2 of that run is this curve too.
# The discretized domain of the other model-based methods is Fig. 5.18's
# tabular grid (12 x 12 x 10 x 4 cells), planned by the same UCT [CHOICE:
# value iteration over the table costs up to a third of a second per step
# here]. Bayesian DP draws one of 20 posterior samples per episode; BOSS
# merges K = 5 samples resampled after B = 10 visits (dirichlet_model's
# defaults; the book gives neither). Q-learning: Fig. 5.18's tile coding
# (8 tilings of 8 tiles per feature, alpha 0.5, epsilon-greedy 0.1).
# Run: texplore reproduce 5.2 --jobs 2
name: fig5_2_car_bayesian
description: "Fig. 5.2: car velocity control, TEXPLORE vs BOSS, Bayesian DP, R-MAX and tile-coding Q-learning"
env: {name: vehicle_velocity, params: {targets: random}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1}}}}
  planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 50, seed: 513, output: results/fig5_2_car_bayesian}
plot:
  window: 5
  title: "Car velocity control: TEXPLORE vs Bayesian methods (book Fig. 5.2)"
  book_figure: "5.2"
  book_result: "50 trials, 1000 episodes: TEXPLORE accrues significantly more reward than BOSS, Bayesian DP, PILCO, R-MAX and tile-coding Q-learning after episode 24 (p < 0.01)."
sweep:
  variants:
    - name: texplore
    - name: bayesian-dp
      set:
        agent.history: 0
        agent.model: {name: dirichlet_model, params: {members: 20, nbins: [12, 12, 10, 4]}}
        agent.explorer: bayesian_dp_like
    - name: boss
      set:
        agent.history: 0
        agent.model: {name: dirichlet_model, params: {members: 5, resample_visits: 10, nbins: [12, 12, 10, 4]}}
        agent.explorer: boss_like
    - name: r-max
      set:
        agent.history: 0
        agent.model: {name: tabular_model, params: {known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
    - name: q-learning-tiles
      set:
        agent.history: 0
        agent.model: null_model
        agent.planner: {name: q_learning, params: {representation: tiles, tilings: 8, tiles: [8], alpha: 0.5}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
