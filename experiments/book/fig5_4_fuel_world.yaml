# Book Fig. 5.4 (Section 5.1.2): average reward per episode on Low Variation
# Fuel World, all methods given the book's 8 seed experiences.
# The book: 50 trials, 300 episodes, 5-episode sliding window, 10 Hz real
# time; TEXPLORE learns fastest, accrues the most cumulative reward and is
# significantly better than all others on episodes 20-32, 36-45, 68-91 and
# 96-110 (p < 0.05); epsilon-greedy (0.1) on TEXPLORE's model is one of them.
# Here: the methods of Sec. 5.1.2 that are explorers on TEXPLORE's model
# (TEXPLORE, epsilon-greedy 0.1, Boltzmann 0.2, Bayesian-DP-like, BOSS-like),
# in deterministic mode (a fixed budget of 100 UCT rollouts per step instead of
# 10 Hz real time), 10 trials x the book's 300 episodes: 31 minutes with --jobs 2
# (about 19 trials would fit in an hour; the book's 50 would take 2.5 hours).
# VARIANCE-BONUS (v = 10) costs three to six times as much per step and has a file
# of its own, fig5_4b_fuel_world_variance_bonus.yaml, with the same seeds.
# Full BOSS and Bayesian DP join with the baselines.
name: fig5_4_fuel_world
description: "Fig. 5.4: Low Variation Fuel World, the exploration methods on TEXPLORE's model"
env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 54, output: results/fig5_4_fuel_world}
plot:
  window: 5
  title: "Low Variation Fuel World (book Fig. 5.4)"
  book_figure: "5.4"
  book_result: "50 trials, 300 episodes, 5-episode window: TEXPLORE learns the policy fastest and has the most cumulative reward; significantly better than every other method on episodes 20-32, 36-45, 68-91 and 96-110 (p < 0.05), never significantly worse."
sweep:
  variants:
    - name: texplore
    - name: epsilon-greedy
      set: {agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}}
    - name: boltzmann
      set: {agent.explorer: {name: boltzmann, params: {tau: 0.2}}}
    - name: bayesian-dp-like
      set: {agent.explorer: bayesian_dp_like}
    - name: boss-like
      set: {agent.explorer: boss_like}
