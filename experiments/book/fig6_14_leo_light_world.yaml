# Book Fig. 6.14 (Section 6.3.2): cumulative reward on the episodic Light World, TEXPLORE-LEO
# against the static strategies it chooses among: Greedy (TEXPLORE), and TEXPLORE-VANIR
# with (v, n, u) = VARIANCE (5, 0, 0), NOVELTY (0, 5, 0), UNVISITED (0, 0, 5),
# LOW V-N (5, 5, 0) and HIGH V-N (80, 80, 0), the task reward kept.
# The book: 30 trials: HIGH V-N is best, then NOVELTY only and LEO; VARIANCE only and Greedy never learn the task.
# LEO: its defaults (the task, VARIANCE, NOVELTY and UNVISITED strategies plus max/min of
# every feature, 2n + 4 in all; beta = 100, eta = 0.1, tau = 0.2: the book gives no beta,
# eta or tau). LEO plans 2n + 5 value functions per step, so it costs that many times
# TEXPLORE.
# Here: 10 trials x 50 episodes (see docs/results.md for the cost).
# Run: texplore reproduce 6.14 --jobs 2
name: fig6_14_leo_light_world
description: "Fig. 6.14: LEO and its strategies on the episodic Light World"
env: {name: light_world, params: {variant: episodic}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 50, seed: 614, output: results/fig6_14_leo_light_world}
plot:
  window: 5
  title: "the episodic Light World: LEO and its strategies (book Fig. 6.14)"
  book_figure: "6.14"
  book_result: "30 trials: HIGH V-N is best, then NOVELTY only and LEO; VARIANCE only and Greedy never learn the task."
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
