# Book Sec. 5.3.2 (Fig. 5.15): Delayed Gridworld, every action takes effect 2
# steps later; TEXPLORE's model takes the last k actions as inputs
# (agent.history). The book: 30 trials; k = 0 fails, k = 2, 3, 4, 5 all learn
# (slowly worse as k grows). Book settings: m = 5 trees, w = 0.6, f = 0.2, the
# env's 2 seeds. Not given by the book: 100 UCT rollouts per step
# (deterministic mode) and the planner's defaults. For scale: the undelayed
# Two Rooms optimum is -11.38 per episode, and the delay adds 2 steps that
# cannot move the agent, so no policy here does better than about -13.4.
name: delayed_gridworld_texplore
env: {name: delayed_gridworld, params: {stochastic: true, delay: 2, seeds: book}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 40, seed: 515, output: results/delayed_gridworld_texplore}
plot:
  window: 1
  title: "Delayed Gridworld, 2-step delay: TEXPLORE with k = 0, 2, 3 (book Fig. 5.15)"
  book_figure: "5.15"
  book_result: "30 trials: k = 0 fails; k = 2, 3, 4, 5 learn."
sweep:
  grid:
    agent.history: [0, 2, 3]
