# Book Sec. 5.5 (Fig. 5.23): Trap Room, TEXPLORE with synchronic arcs beside
# TEXPLORE with independent features. The book: 30 trials, 300 episodes,
# 20-episode window; with arcs TEXPLORE converges to the optimum -9.0, without
# them to -26.5. Book settings: m = 5 trees, w = 0.55, f = 0.2, gamma 0.998,
# one goal seed. Facts compared against (docs/domains/trap_room.md): the exact optimum -8.78;
# the independent-feature model's optimal policy scores -24.87 in the true
# dynamics. Not given by the book: 100 UCT rollouts per step (deterministic
# mode), max_depth 200 (the code's) and what a rollout that reaches it is
# worth. Book Alg. A.2 line 26 counts it as 0; with gamma 0.998 (a horizon of
# 500 steps) that makes 200 steps of wandering cost only -181, less than one
# -250 trap, and in one of 10 trials the agent, after entering traps in its
# first episode, stayed west of them for every later 1000-step episode
# (docs/results.md). The 2015 code bootstraps from max_a Q there instead
# (max_depth_value: max_q), which this run uses.
name: trap_room_texplore
env: {name: trap_room, params: {stochastic: true, seeds: true}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.55, feature_drop: 0.2}}
      synchronic_arcs: true
  planner: {name: uct_planner, params: {max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 523, output: results/trap_room_texplore}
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
