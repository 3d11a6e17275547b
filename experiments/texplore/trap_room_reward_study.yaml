# What makes a factored model's Trap Room policy worse (issue: the book's
# independent-feature TEXPLORE converges to -26.5, ours to -10.8; see
# docs/results.md, "Trap Room: synchronic arcs vs independent features").
# Two readings are crossed, with independent features throughout:
#   agent.model.params.reward_inputs: state_action (book Alg. A.3 line 14:
#     the reward is learned from <s, a>) or transition (also from s', so a
#     phantom diagonal move into the trap above the goal carries its -250);
#   env.params.trap_penalty: entering (the -250 is paid on the step into the
#     trap) or leaving (on the step out of it, which an <s, a> reward model
#     charges to any simulated visit of the trap).
# The same four with synchronic arcs check that neither change moves the
# correct model off the optimum. Settings otherwise as
# trap_room.yaml (the book's m = 5, w = 0.55, f = 0.2; UCT bootstraps from
# max_a Q at max_depth). 10 trials x 300 episodes per run (the book: 30).
# Run: texplore sweep experiments/texplore/trap_room_reward_study.yaml --jobs 2
#      texplore summarize results/trap_room_reward_study --episodes 281-300
name: trap_room_reward_study
env: {name: trap_room, params: {stochastic: true, seeds: true, trap_penalty: entering}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.55, feature_drop: 0.2}}
      synchronic_arcs: false
      reward_inputs: state_action
  planner: {name: uct_planner, params: {max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 523, output: results/trap_room_reward_study}
plot:
  window: 20
  title: "Trap Room: where the independent model's penalty comes from"
  book_figure: "5.23"
  book_result: "30 trials: with synchronic arcs -9.0 (the optimum); independent features -26.5."
sweep:
  grid:
    agent.model.params.reward_inputs: [state_action, transition]
    env.params.trap_penalty: [entering, leaving]
  variants:
    - name: independent
    - name: arcs
      set: {agent.model.params.synchronic_arcs: true}
