# Book Fig. 6.1 (Section 6.1.2): average reward per episode on Taxi without seed
# experiences; TEXPLORE-EE (V_min = -10, a single C4.5 tree per feature) against
# R-MAX (m = 10) and TEXPLORE (forest of 5 C4.5 trees, greedy).
# The book: 30 trials, 200 episodes; TEXPLORE-EE gets significantly more cumulative
# reward than TEXPLORE, Q-learning (epsilon = 0.1) and R-MAX (p < 0.001); TEXPLORE does
# very poorly: it learns that PICK-UP and DROP-OFF cost -10 and stops trying them.
# Here: 10 trials x 50 episodes (TEXPLORE, stuck at the 1000-step cap, costs about 7 s of
# CPU per episode, so the book's 30 x 200 would take over 5 hours with --jobs 2); deterministic mode (a
# fixed planning budget of 100 UCT rollouts per step), so every number repeats.
# Q-learning joins when the baselines land.
# Run: texplore reproduce 6.1 --jobs 2
name: fig6_1_taxi
description: "Fig. 6.1: Taxi without seeds, TEXPLORE-EE vs R-MAX vs TEXPLORE"
env: {name: taxi, params: {seeds: none}}
agent:
  model: {name: texplore_model, params: {learner: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: texplore_ee, params: {v_min: -10}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 50, seed: 61, output: results/fig6_1_taxi}
plot:
  window: 5
  title: "Taxi, no seeds (book Fig. 6.1)"
  book_figure: "6.1"
  book_result: "30 trials, 200 episodes: TEXPLORE-EE gets significantly more cumulative reward than TEXPLORE, Q-learning and R-MAX (p < 0.001); TEXPLORE stops trying PICK-UP and DROP-OFF."
sweep:
  variants:
    - name: texplore-ee
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {known_count: 10, optimistic: true}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
        agent.explorer: greedy
    - name: texplore
      set:
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
        agent.explorer: greedy
    - name: q-learning
      set:
        agent.model: null_model
        agent.planner: {name: q_learning, params: {alpha: 0.3, nbins: [0]}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
