# Book Fig. 6.12 (Section 6.3.2): cumulative reward on Fuel World, TEXPLORE-LEO
# against the static strategies it chooses among: Greedy (TEXPLORE), and TEXPLORE-VANIR
# with (v, n, u) = VARIANCE (5, 0, 0), NOVELTY (0, 5, 0), UNVISITED (0, 0, 5),
# LOW V-N (5, 5, 0) and HIGH V-N (80, 80, 0), the task reward kept.
# The book: 30 trials, 200 episodes: VARIANCE only is best, then LEO and Greedy; on cumulative reward VARIANCE, LEO and Greedy are significantly better than the rest (p < 0.001). Final 5 episodes: VARIANCE -86.1, Greedy -121.7, LEO -127.4, UNVISITED -308.1, LOW V-N -392.3, NOVELTY -405.6, HIGH V-N -481.8.
# LEO: its defaults (the task, VARIANCE, NOVELTY and UNVISITED strategies plus max/min of
# every feature, 2n + 4 in all; beta = 100, eta = 0.1, tau = 0.2: the book gives no beta,
# eta or tau). LEO plans 2n + 5 value functions per step, so it costs that many times
# TEXPLORE.
# Here: 10 trials x 100 episodes asked; recorded in docs/results.md: 10 trials x 5 episodes
# for all seven, and x 30 (--run NAME --episodes 30) for Greedy, NOVELTY, UNVISITED, LEO,
# VARIANCE and LOW V-N; 28 ms of CPU per step for LEO, 43 for LOW V-N, 52 for VARIANCE.
# Run: texplore reproduce 6.12 --jobs 2
name: fig6_12_leo_fuel_world
description: "Fig. 6.12: LEO and its strategies on Fuel World"
env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 100, seed: 612, output: results/fig6_12_leo_fuel_world}
plot:
  window: 5
  title: "Fuel World: LEO and its strategies (book Fig. 6.12)"
  book_figure: "6.12"
  book_result: "30 trials, 200 episodes: VARIANCE only is best, then LEO and Greedy; on cumulative reward VARIANCE, LEO and Greedy are significantly better than the rest (p < 0.001). Final 5 episodes: VARIANCE -86.1, Greedy -121.7, LEO -127.4, UNVISITED -308.1, LOW V-N -392.3, NOVELTY -405.6, HIGH V-N -481.8."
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
