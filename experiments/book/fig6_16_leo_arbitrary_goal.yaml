# Book Fig. 6.16 (Section 6.3.2): cumulative reward on Arbitrary Goal, TEXPLORE-LEO
# against the static strategies it chooses among: Greedy (TEXPLORE), and TEXPLORE-VANIR
# with (v, n, u) = VARIANCE (5, 0, 0), NOVELTY (0, 5, 0), UNVISITED (0, 0, 5),
# LOW V-N (5, 5, 0) and HIGH V-N (80, 80, 0), the task reward kept.
# The book: 30 trials, 200 episodes: UNVISITED only is best, then NOVELTY only and LOW V-N, then LEO; none of them is significantly better than LEO on the other tasks.
# LEO: its defaults (the task, VARIANCE, NOVELTY and UNVISITED strategies plus max/min of
# every feature, 2n + 4 in all; beta = 100, eta = 0.1, tau = 0.2: the book gives no beta,
# eta or tau). LEO plans 2n + 5 value functions per step, so it costs that many times
# TEXPLORE.
# Here: 10 trials x 100 episodes asked; recorded in docs/results.md: 10 trials x 30 episodes
# (--episodes 30), LEO's weights in strategies.csv.
# Run: texplore reproduce 6.16 --jobs 2
name: fig6_16_leo_arbitrary_goal
description: "Fig. 6.16: LEO and its strategies on Arbitrary Goal"
env: arbitrary_goal
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 100, seed: 616, output: results/fig6_16_leo_arbitrary_goal}
plot:
  window: 5
  title: "Arbitrary Goal: LEO and its strategies (book Fig. 6.16)"
  book_figure: "6.16"
  book_result: "30 trials, 200 episodes: UNVISITED only is best, then NOVELTY only and LOW V-N, then LEO; none of them is significantly better than LEO on the other tasks."
sweep:
  variants:
    - name: greedy
    - name: variance
      set: {agent.explorer: {name: vanir, params: {v: 5, n: 0, u: 0, task_reward: add}}}
    - name: novelty
      set: {agent.explorer: {name: vanir, params: {v: 0, n: 5, u: 0, task_reward: add}}}
    - name: unvisited
      set: {agent.explorer: {name: vanir, params: {v: 0, n: 0, u: 5, task_reward: add}}}
    - name: low-v-n
      set: {agent.explorer: {name: vanir, params: {v: 5, n: 5, u: 0, task_reward: add}}}
    - name: high-v-n
      set: {agent.explorer: {name: vanir, params: {v: 80, n: 80, u: 0, task_reward: add}}}
    - name: leo
      set: {agent.explorer: leo, architecture.objective_rollouts: shared}
