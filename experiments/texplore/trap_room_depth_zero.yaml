# Trap Room as experiments/texplore/trap_room.yaml but with the planner's
# default value at max_depth (the book's 0), for the comparison in
# docs/results.md. One arcs trial (the second) did not reach the goal in any
# of the 8 episodes observed, each 1000 steps and about 27 s, so this file
# takes hours; the other 19 trials take minutes.
name: trap_room_texplore_depth_zero
env: {name: trap_room, params: {stochastic: true, seeds: true}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.55, feature_drop: 0.2}}
      synchronic_arcs: true
  planner: uct_planner   # the planner's default: the book's 0 at max_depth
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 523, output: results/trap_room_texplore_depth_zero}
plot:
  window: 20
  title: "Trap Room: synchronic arcs vs independent features (book Fig. 5.23)"
  book_figure: "5.23"
  book_result: "30 trials: with synchronic arcs -9.0 (the optimum); independent features -26.5."
sweep:
  variants:
    - name: arcs
    - name: independent
      set: {agent.model.params.synchronic_arcs: false}
