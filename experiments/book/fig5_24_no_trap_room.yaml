# Book Fig. 5.24 (Section 5.5): average reward on No Trap Room: the same grid
# without traps, where an independent model is optimal too and the extra
# inputs of synchronic arcs must not slow TEXPLORE down.
# The book: 30 trials, 300 episodes, 20-episode sliding window;
# both model types reach the optimum (computed -7.73); factored R-MAX with
# arcs needs about 28 extra episodes; TEXPLORE is as fast with or without.
# Here: 3 trials x 60 episodes, 10-episode window; factored R-MAX is not a
# plugin yet, so TEXPLORE with and without arcs and R-MAX (tabular) run.
name: fig5_24_no_trap_room
description: "Fig. 5.24: No Trap Room, TEXPLORE with and without synchronic arcs, R-MAX"
env: {name: no_trap_room}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.55, feature_drop: 0.2}}
      synchronic_arcs: false
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 60, seed: 524, output: results/fig5_24_no_trap_room}
plot:
  window: 10
  title: "No Trap Room (book Fig. 5.24)"
  book_figure: "5.24"
  book_result: "30 trials, 300 episodes, 20-episode window: both model types reach the optimal policy (computed -7.73); factored R-MAX with synchronic arcs needs about 28 extra episodes but still beats R-MAX; TEXPLORE learns equally fast with or without the extra inputs."
sweep:
  variants:
    - name: texplore
    - name: texplore-arcs
      set: {agent.model.params.synchronic_arcs: true}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {known_count: 5}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
