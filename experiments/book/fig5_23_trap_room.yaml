# Book Fig. 5.23 (Section 5.5): average reward on Trap Room, where the
# features move together and a model that predicts them independently finds
# a worse policy; synchronic arcs (book Eqs. 6-8) fix it.
# The book: 30 trials, 300 episodes, 20-episode sliding window; models with
# synchronic arcs converge to the optimum -9.0, independent ones to -26.5
# (TEXPLORE) and -32.7 (factored R-MAX); R-MAX reaches the optimum slowly.
# Here: 3 trials x 60 episodes, 10-episode window; factored R-MAX is not a
# plugin yet, so TEXPLORE with and without arcs and R-MAX (tabular) run.
name: fig5_23_trap_room
description: "Fig. 5.23: Trap Room, TEXPLORE with and without synchronic arcs, R-MAX"
env: {name: trap_room, params: {stochastic: true, seeds: true}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.55, feature_drop: 0.2}}
      synchronic_arcs: false
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 60, seed: 523, output: results/fig5_23_trap_room}
plot:
  window: 10
  title: "Trap Room (book Fig. 5.23)"
  book_figure: "5.23"
  book_result: "30 trials, 300 episodes, 20-episode window: with synchronic arcs both methods converge to the optimum -9.0 and are significantly better after episode 70 (p < 0.0005); without arcs TEXPLORE converges to -26.5 and factored R-MAX to -32.7; R-MAX reaches the optimum more slowly."
sweep:
  variants:
    - name: texplore
    - name: texplore-arcs
      set: {agent.model.params.synchronic_arcs: true}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {known_count: 5}}
        agent.planner: {name: value_iteration, params: {epsilon: 0.001}}
