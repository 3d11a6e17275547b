# Book Fig. 5.25 (Section 5.5): average reward on Independent Feature Trap
# Room, whose slips are diagonal, so the features change independently
# and synchronic arcs are extra inputs only.
# The book: 30 trials, 300 episodes, 20-episode sliding window;
# all methods reach the optimum (computed -8.71); factored R-MAX with arcs
# is slower than without but faster than R-MAX; TEXPLORE is the same either way.
# Here: 3 trials x 60 episodes, 10-episode window; factored R-MAX is not a
# plugin yet, so TEXPLORE with and without arcs and R-MAX (tabular) run.
name: fig5_25_independent_feature_trap_room
description: "Fig. 5.25: Independent Feature Trap Room, TEXPLORE with and without synchronic arcs, R-MAX"
env: {name: independent_feature_trap_room}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.55, feature_drop: 0.2}}
      synchronic_arcs: false
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 60, seed: 525, output: results/fig5_25_independent_feature_trap_room}
plot:
  window: 10
  title: "Independent Feature Trap Room (book Fig. 5.25)"
  book_figure: "5.25"
  book_result: "30 trials, 300 episodes, 20-episode window: all methods reach the optimum (computed -8.71); factored R-MAX with arcs is slower than without arcs but faster than R-MAX; TEXPLORE is the same with or without arcs."
sweep:
  variants:
    - name: texplore
    - name: texplore-arcs
      set: {agent.model.params.synchronic_arcs: true}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {known_count: 5}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
