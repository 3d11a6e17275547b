# Book Fig. 6.18 (Section 6.4): cumulative reward on Two Room, a haystack
# domain without seed experiences.
# The book: 30 trials, 200 episodes; TEXPLORE-EE and TEXPLORE-LEO best,
# TEXPLORE next, ahead of NO-EXPLORATION, VANIR, Q-learning and R-MAX (m = 10).
# Here: 10 trials x 100 episodes (see docs/results.md for the cost), and the
# methods the plugins implement: TEXPLORE, NO-EXPLORATION (one C4.5 tree per
# feature, greedy), TEXPLORE-EE (a single C4.5 tree per feature; the book gives
# no V_min for Two Room, so Taxi's -10 is used), TEXPLORE-VANIR (v = 5, n = 5),
# TEXPLORE-LEO (its defaults) and R-MAX (tabular model, m = 10, value iteration),
# and tabular Q-learning (epsilon-greedy 0.1).
# The four others take about 10 minutes together with --jobs 2, Q-learning a second;
# VANIR takes 20 to 30 minutes per trial (its episodes run to the 1000-step cap),
# LEO plans its objectives on the shared budget of 100 rollouts per step:
# docs/results.md has the measurements.
# Run: texplore reproduce 6.18   (or texplore sweep this file && texplore plot results/fig6_18_two_rooms)
name: fig6_18_two_rooms
description: "Fig. 6.18: cumulative reward on Two Room, the Sec. 6.4 comparison"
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
experiment: {trials: 10, episodes: 100, seed: 618, output: results/fig6_18_two_rooms}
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
    - name: texplore-ee
      set:
        agent.model.params.learner: c45_tree
        agent.explorer: {name: texplore_ee, params: {v_min: -10}}
    - name: vanir
      set: {agent.explorer: {name: vanir, params: {v: 5, n: 5, task_reward: add}}}
    - name: leo
      set: {agent.explorer: leo, architecture.objective_rollouts: shared}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {known_count: 10, optimistic: true}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
    - name: q-learning
      set:
        agent.model: null_model
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0]}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
