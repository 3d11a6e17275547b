# Book Fig. 6.19 (Section 6.4): cumulative reward on Stock Trading (3 sectors of 2 stocks,
# a continuing task without seeds): NO-EXPLORATION (one C4.5 tree per feature, greedy),
# TEXPLORE, TEXPLORE-EE (V_min = 0, the book's value here), TEXPLORE-VANIR (v = 5, n = 5),
# TEXPLORE-LEO and R-MAX (m = 10).
# The book: 30 trials; TEXPLORE and TEXPLORE-LEO get significantly more cumulative reward
# than the others (p < 0.001) and do not differ from each other.
# The task never ends: each "episode" here is 100 steps from a fresh uniform start,
# 30 of them (3,000 steps per trial; the book's time-constrained lifetime is 6,144).
# Here: 10 trials, deterministic mode (100 UCT rollouts per step); Q-learning joins with
# the baselines.
# Run: texplore reproduce 6.19 --jobs 2
name: fig6_19_stock_trading
description: "Fig. 6.19: Stock Trading, the Sec. 6.4 comparison"
env: stock_trading
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 30, max_steps: 100, seed: 619, output: results/fig6_19_stock_trading}
plot:
  window: 1
  title: "Stock Trading (book Fig. 6.19)"
  book_figure: "6.19"
  book_result: "30 trials: TEXPLORE and TEXPLORE-LEO get significantly more cumulative reward than the others (p < 0.001) and do not differ from each other."
sweep:
  variants:
    - name: texplore
    - name: no-exploration
      set: {agent.model.params.learner: {name: random_forest, params: {trees: 1, sample_prob: 1.0, feature_drop: 0.0}}}
    - name: texplore-ee
      set:
        agent.model.params.learner: c45_tree
        agent.explorer: {name: texplore_ee, params: {v_min: 0}}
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
