# Book Figs. 6.4 and 6.5 (Section 6.1.2): cumulative reward on Penalty Kick, and the
# share of kicks that score at each ball position over the final episodes, for
# TEXPLORE-EE (V_min = 8.0, a single C4.5 tree per feature), R-MAX (m = 10) and
# TEXPLORE. The env is a kinematic surrogate of the book's Webots/Nao task (1,120 states,
# the same actions and rewards; `texplore describe penalty_kick`): the numbers are the
# surrogate's, not the robot's.
# The book: 30 trials, 1500 episodes; TEXPLORE-EE has the most cumulative reward after
# 1500 episodes and a better final policy than R-MAX; the model-based methods learn to
# score from the hard offsets of 74-84 mm, where Q-learning fails.
# Fig. 6.5 comes from the recorded visits: an episode's X (the ball's image column) is
# constant, and it scored when its return is positive (docs/results.md has the command).
# Here: 10 trials x 300 episodes, deterministic mode (100 UCT rollouts per step): 5 s for
# the whole sweep. Not the book's 1500 episodes: after about episode 500 TEXPLORE-EE's
# explore mode runs some episodes into the 1000-step cap (an open problem recorded in
# docs/results.md), and one trial of 1500 episodes took over 8 minutes.
# Run: texplore reproduce 6.4 --jobs 2
name: fig6_4_penalty_kick
description: "Figs. 6.4/6.5: Penalty Kick surrogate, TEXPLORE-EE vs R-MAX vs TEXPLORE"
env: penalty_kick
agent:
  model: {name: texplore_model, params: {learner: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: texplore_ee, params: {v_min: 8}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 64, output: results/fig6_4_penalty_kick, record_visits: true}
plot:
  window: 20
  title: "Penalty Kick surrogate (book Figs. 6.4, 6.5)"
  book_figure: "6.4, 6.5"
  book_result: "30 trials, 1500 episodes (Webots): TEXPLORE-EE has the highest cumulative reward and a better final policy than R-MAX; the model-based methods score from the 74-84 mm offsets."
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
