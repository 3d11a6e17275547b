# Book Fig. 5.15 (Section 5.3.2): average reward per episode on Delayed
# Gridworld, where every action takes effect 2 steps later; TEXPLORE's model
# takes the last k actions as inputs (agent.history).
# The book: 30 trials; TEXPLORE with k = 2, 3, 4, 5 all learn (slowly worse as
# k grows), k = 0 fails, and TEXPLORE with k = 2 and 3 gets significantly more
# reward than MBS-R-MAX with the correct k = 2 over the first 13 episodes
# (p < 0.0005). SARSA(lambda) was also run.
# Here: 3 trials x 40 episodes (docs/results.md has 10), TEXPLORE with k = 0,
# 2, 3, and MBS-R-MAX (Walsh et al. 2009: a tabular R-MAX model of the
# undelayed MDP, value iteration on it, acting for the state the pending
# actions lead to) with the correct delay 2 and the wrong delay 3. Not given by
# the book: R-MAX's m (5 here, for the 0.8/0.1/0.1 moves). SARSA(lambda) is
# not run here.
name: fig5_15_delayed_gridworld
description: "Fig. 5.15: Delayed Gridworld (2-step delay), TEXPLORE with k = 0, 2, 3 past actions, MBS-R-MAX with k = 2, 3"
env: {name: delayed_gridworld, params: {stochastic: true, delay: 2, seeds: book}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 40, seed: 515, output: results/fig5_15_delayed_gridworld}
plot:
  window: 1
  title: "Delayed Gridworld, 2-step delay (book Fig. 5.15)"
  book_figure: "5.15"
  book_result: "30 trials: TEXPLORE with k = 2, 3, 4, 5 all learn, performance degrading slowly as k grows; k = 0 fails; MBS-R-MAX with the wrong delay (k = 3) fails; TEXPLORE with k = 2 and 3 gets significantly more reward than MBS-R-MAX with the correct k = 2 over the first 13 episodes (p < 0.0005)."
sweep:
  variants:
    - {name: texplore_k0, set: {agent.history: 0}}
    - {name: texplore_k2, set: {agent.history: 2}}
    - {name: texplore_k3, set: {agent.history: 3}}
    - name: mbs_rmax_k2
      set:
        agent.history: 2
        agent.model: {name: tabular_model, params: {action_delay: 2, known_count: 5, nbins: [0]}}
        agent.planner: {name: mbs, params: {delay: 2, planner: {name: value_iteration, params: {nbins: [0]}}}}
    - name: mbs_rmax_k3
      set:
        agent.history: 3
        agent.model: {name: tabular_model, params: {action_delay: 3, known_count: 5, nbins: [0]}}
        agent.planner: {name: mbs, params: {delay: 3, planner: {name: value_iteration, params: {nbins: [0]}}}}
