# Book Fig. 6.17 (Section 6.4): cumulative reward on Taxi given the 8 landmark seed
# experiences (a DROP-OFF success and a PICK-UP at each landmark): NO-EXPLORATION (one
# C4.5 tree per feature, greedy), TEXPLORE, TEXPLORE-EE (V_min = -10), TEXPLORE-VANIR
# (v = 5, n = 5), TEXPLORE-LEO and R-MAX (m = 10).
# The book: 30 trials, 200 episodes; every TEXPLORE-based method beats Q-learning and
# R-MAX (p < 0.001), and TEXPLORE gets significantly more than TEXPLORE-EE and
# NO-EXPLORATION (p < 0.01).
# Here: 10 trials x 50 episodes, deterministic mode (100 UCT rollouts per step); tabular
# Q-learning (epsilon-greedy 0.1) is the q-learning variant.
# Run: texplore reproduce 6.17 --jobs 2
name: fig6_17_taxi_seeds
description: "Fig. 6.17: Taxi with the landmark seeds, the Sec. 6.4 comparison"
env: {name: taxi, params: {seeds: landmarks}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 50, seed: 617, output: results/fig6_17_taxi_seeds}
plot:
  window: 5
  title: "Taxi with landmark seeds (book Fig. 6.17)"
  book_figure: "6.17"
  book_result: "30 trials, 200 episodes: all TEXPLORE-based methods beat Q-learning and R-MAX (p < 0.001); TEXPLORE beats TEXPLORE-EE and NO-EXPLORATION (p < 0.01)."
sweep:
  variants:
    - name: texplore
    - name: no-exploration
      set: {agent.model.params.learner: {name: random_forest, params: {trees: 1, sample_prob: 1.0, feature_drop: 0.0}}}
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
