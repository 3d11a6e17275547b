# Book Fig. 6.15 (Section 6.3.2): cumulative reward on Sensor Goal, TEXPLORE-LEO
# against the static strategies it chooses among: Greedy (TEXPLORE), and TEXPLORE-VANIR
# with (v, n, u) = VARIANCE (5, 0, 0), NOVELTY (0, 5, 0), UNVISITED (0, 0, 5),
# LOW V-N (5, 5, 0) and HIGH V-N (80, 80, 0), the task reward kept.
# The book: 30 trials, 200 episodes: LEO accrues significantly more reward than every other method (p < 0.005).
# LEO: its defaults (the task, VARIANCE, NOVELTY and UNVISITED strategies plus max/min of
# every feature, 2n + 4 in all; beta = 100, eta = 0.1, tau = 0.2: the book gives no beta,
# eta or tau). LEO plans 2n + 5 value functions per step, so it costs that many times
# TEXPLORE.
# Here: 10 trials x 100 episodes asked; recorded in docs/results.md: 10 trials of
# 10 episodes (LEO, Greedy, NOVELTY), 5 (UNVISITED, VARIANCE) and 3 (HIGH V-N, LOW V-N),
# run with --run NAME --episodes K (38 to 80 ms of CPU per step with an intrinsic reward).
# Run: texplore reproduce 6.15 --jobs 2
name: fig6_15_leo_sensor_goal
description: "Fig. 6.15: LEO and its strategies on Sensor Goal"
env: sensor_goal
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 100, seed: 615, output: results/fig6_15_leo_sensor_goal}
plot:
  window: 5
  title: "Sensor Goal: LEO and its strategies (book Fig. 6.15)"
  book_figure: "6.15"
  book_result: "30 trials, 200 episodes: LEO accrues significantly more reward than every other method (p < 0.005)."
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
