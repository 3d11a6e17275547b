# Book Fig. 5.13 (Section 5.3.1): average reward per episode on the simulated
# car's velocity control (random start and target velocities), where the
# brake's actuator lags (slow to start, fast, then slow near its target):
# TEXPLORE with k = 0-3 past actions as model inputs, MBS with k = 1-3 and a
# tabular model with k = 2.
# The book: 50 trials, 1000 episodes, 5-episode sliding window; TEXPLORE with
# k = 1, 2, 3 receive significantly more reward than the other methods after
# episode 45 (p < 0.005), k = 1 learns fastest (best through episode 80), k = 2
# best after that; k = 0 learns a poor policy; the three MBS methods and the
# tabular model do not learn at all.
# Here: deterministic mode (100 UCT rollouts per step; the book ran its RTMBA
# in real time), 10 trials x 50 episodes, what fits in half an hour with
# --jobs 2 (the book's separation comes after episode 45: this shows the start).
# TEXPLORE as in Fig. 5.1's file (forests of 5 M5 trees, w = 0.6, f = 0.2,
# lambda 0.05, UCT on 12 x 120 x 10 x 4 value cells) with lazy trees
# (split_recheck 0.1, docs/performance.md) so that a trial's cost stays flat. MBS: the book combined it
# with TEXPLORE's models; texplore_model has no undelayed-MDP option, so MBS here
# learns R-MAX's tabular model of the undelayed MDP (m = 5, the 12 x 12 x 10 x 4
# cells of Fig. 5.18's tabular methods) and plans on it with TEXPLORE's UCT
# (value iteration over the table costs up to a third of a second per step
# here, too slow for 100 episodes) [CHOICE]. The tabular model with k = 2: the
# same table keyed by the state and the last 2 actions, planned by the same UCT.
# Run: texplore reproduce 5.13 --jobs 2
name: fig5_13_car_delays
description: "Fig. 5.13: car with the brake's lag, TEXPLORE with k = 0-3, MBS k = 1-3, tabular k = 2"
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
experiment: {trials: 10, episodes: 50, seed: 513, output: results/fig5_13_car_delays}
plot:
  window: 5
  title: "Car with brake lag: action histories and MBS (book Fig. 5.13)"
  book_figure: "5.13"
  book_result: "50 trials, 1000 episodes: TEXPLORE with k = 1, 2, 3 beat the others after episode 45 (p < 0.005); k = 0 learns a poor policy; MBS k = 1-3 and the tabular model (k = 2) do not learn."
sweep:
  variants:
    - {name: texplore_k0, set: {agent.history: 0}}
    - {name: texplore_k1, set: {agent.history: 1}}
    - {name: texplore_k2, set: {agent.history: 2}}
    - {name: texplore_k3, set: {agent.history: 3}}
    - name: mbs_k1
      set:
        agent.history: 1
        agent.model: {name: tabular_model, params: {action_delay: 1, known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: mbs, params: {delay: 1, planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}}}
    - name: mbs_k2
      set:
        agent.history: 2
        agent.model: {name: tabular_model, params: {action_delay: 2, known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: mbs, params: {delay: 2, planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}}}
    - name: mbs_k3
      set:
        agent.history: 3
        agent.model: {name: tabular_model, params: {action_delay: 3, known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
        agent.planner: {name: mbs, params: {delay: 3, planner: {name: uct_planner, params: {lambda: 0.05, nbins: [12, 120, 10, 4]}}}}
    - name: tabular_k2
      set:
        agent.history: 2
        agent.model: {name: tabular_model, params: {known_count: 5, optimistic: true, nbins: [12, 12, 10, 4]}}
