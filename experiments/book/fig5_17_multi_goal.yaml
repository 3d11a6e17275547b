# Book Fig. 5.17 (Section 5.3.2): average reward per episode on Multi-Goal, the
# Two Room grid with two goal cells of which one, drawn at each reset and not
# observed, is active. TEXPLORE's model takes the last k actions as inputs, so
# after the agent has entered the inactive goal its model can predict that the
# other one pays; MBS-R-MAX learns a model of the observable MDP and cannot.
# The book: TEXPLORE with k = 2 and k = 3 perform well; MBS-R-MAX does not
# uncover the hidden goal.
# Here: the book's trial count of the section (30; the figure's caption gives
# none), 40 episodes (docs/results.md records k = 3 at 22 of the 30 trials). TEXPLORE as in Fig. 5.15's file (C4.5 forests, w = 0.6,
# f = 0.2, 100 rollouts per step, the planner's defaults), k = 0, 2, 3. The
# env has no seeds (the book gives none for this task). MBS-R-MAX: the actions
# here take effect at once, so its correct delay is 0, where MBS acts for the
# state itself and the agent is R-MAX (m = 5 as in Fig. 5.15's file) on the
# observable grid; the delay-2 MBS-R-MAX of Fig. 5.15 is run beside it.
# Run: texplore reproduce 5.17 --jobs 2
name: fig5_17_multi_goal
description: "Fig. 5.17: Multi-Goal (hidden active goal), TEXPLORE with k = 0, 2, 3 past actions, MBS-R-MAX"
env: {name: multi_goal, params: {stochastic: true}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 40, seed: 517, output: results/fig5_17_multi_goal}
plot:
  window: 1
  title: "Multi-Goal, hidden goal (book Fig. 5.17)"
  book_figure: "5.17"
  book_result: "TEXPLORE with k = 2 and k = 3 perform well; MBS-R-MAX learns a model of the fully observable MDP and cannot uncover which goal is active."
sweep:
  variants:
    - {name: texplore_k0, set: {agent.history: 0}}
    - {name: texplore_k2, set: {agent.history: 2}}
    - {name: texplore_k3, set: {agent.history: 3}}
    - name: mbs_rmax_k0
      set:
        agent.history: 0
        agent.model: {name: tabular_model, params: {known_count: 5, nbins: [0]}}
        agent.planner: {name: mbs, params: {delay: 0, planner: {name: value_iteration, params: {nbins: [0]}}}}
    - name: mbs_rmax_k2
      set:
        agent.history: 2
        agent.model: {name: tabular_model, params: {action_delay: 2, known_count: 5, nbins: [0]}}
        agent.planner: {name: mbs, params: {delay: 2, planner: {name: value_iteration, params: {nbins: [0]}}}}
