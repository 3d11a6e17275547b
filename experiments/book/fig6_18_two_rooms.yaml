# Book Fig. 6.18 (Section 6.4): cumulative reward on Two Room, a haystack
# domain without seed experiences.
# The book: 30 trials, 200 episodes; TEXPLORE-EE and TEXPLORE-LEO best,
# TEXPLORE next, ahead of NO-EXPLORATION, VANIR, Q-learning and R-MAX (m = 10).
# Here: 4 trials x 100 episodes (a few minutes on 2 cores), and the methods the
# plugins implement: TEXPLORE, NO-EXPLORATION (one C4.5 tree per feature,
# greedy) and R-MAX (tabular model, m = 10, value iteration).
# Run: texplore reproduce 6.18   (or texplore sweep this file && texplore plot results/fig6_18_two_rooms)
name: fig6_18_two_rooms
description: "Fig. 6.18: cumulative reward on Two Room (TEXPLORE, no exploration, R-MAX)"
env:
  name: two_rooms
  params: {stochastic: true, seeds: book}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 4, episodes: 100, seed: 618, output: results/fig6_18_two_rooms}
plot:
  window: 1
  title: "Two Room (book Fig. 6.18)"
  book_figure: "6.18"
  book_result: "30 trials, 200 episodes: TEXPLORE-EE and TEXPLORE-LEO get significantly more cumulative reward than all others (p < 0.01); TEXPLORE beats NO-EXPLORATION, VANIR, Q-learning and R-MAX. With doorway and goal seeds TEXPLORE gets the most of all."
sweep:
  variants:
    - name: texplore
    - name: no-exploration
      set: {agent.model.params.learner: c45_tree}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {known_count: 10, optimistic: true}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
