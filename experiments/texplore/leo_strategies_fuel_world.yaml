# Beyond the book: TEXPLORE-LEO on Fuel World (book Fig. 6.12's settings)
# with and without the 2n feature strategies. Fuel World's one-step rewards
# span [-400, 0] and gamma is 0.99, so Eq. 26 gives J-hat = 1 + J / 40000
# (J the discounted return): about 0.99 for an episode that runs out of fuel
# early, and Eq. 24 moved no weight of fig6_12's LEO more than 0.014 from its
# start at 1.0 in 30 episodes. At beta = 100, Eq. 23 then draws the
# strategies almost uniformly: max:/min: of ROW, COL and FUEL about half the
# time at the 30th episode (docs/results.md, Fig. 6.12). 'task-and-vanir'
# keeps only the task, VARIANCE, NOVELTY and UNVISITED strategies
# (feature_strategies: false). Measured at 10 x 30 (docs/results.md): it does
# no better (-2733.3 +- 874.3 over episodes 1-30 against -3048.1 +- 887.7,
# p = 0.58) and its visits lie by the fuel stations as much (24% of them in a
# station row, LEO 26%): the feature strategies are not the cause.
# 'book' is fig6_12's LEO run, the same seed; 'greedy' is fig6_12's Greedy
# run, for reference. Visits are recorded (they change no decision), so
# texplore plot draws where each run's episodes go.
# 10 trials x 30 episodes (fig6_12's runs were recorded at 10 x 30).
# Run: texplore run experiments/texplore/leo_strategies_fuel_world.yaml --jobs 2
#      texplore summarize results/leo_strategies_fuel_world --episodes 1-30 --against book
#      texplore plot results/leo_strategies_fuel_world
name: leo_strategies_fuel_world
description: "LEO with and without the feature strategies, Fuel World"
env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: leo
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100, objective_rollouts: shared}
experiment: {trials: 10, episodes: 30, seed: 612, output: results/leo_strategies_fuel_world, record_visits: true}
plot:
  window: 5
  title: "Fuel World: LEO with and without the feature strategies"
  heatmap: {x: COL, y: ROW, episodes: 10}
sweep:
  variants:
    - name: book
    - name: greedy
      set: {agent.explorer: greedy}
    - name: task-and-vanir
      set: {agent.explorer: {name: leo, params: {feature_strategies: false}}}
