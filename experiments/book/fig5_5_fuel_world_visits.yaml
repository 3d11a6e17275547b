# Book Figs. 5.5 and 5.6 (Section 5.1.2): heat maps of the average number of
# visits to each cell over the first and the final 50 episodes of the
# deterministic Fuel World, averaged over trials and fuel levels, for the
# low and the high variation station costs. TEXPLORE explores the stations
# less where they are costly.
# The book: 50 trials, first and final 50 of 300 episodes.
# Here: 3 trials x 60 episodes, first and last 20 episodes
# (plot.heatmap.episodes). The heat maps need the runner to record visits
# (experiment.record_visits); the learning curves are drawn in any case.
name: fig5_5_fuel_world_visits
description: "Figs. 5.5/5.6: Fuel World state-visit heat maps, low and high variation"
env: {name: fuel_world, params: {variation: low, stochastic: false, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: uct_planner
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 60, seed: 55, output: results/fig5_5_fuel_world_visits, record_visits: true}
plot:
  window: 5
  title: "Deterministic Fuel World visits (book Figs. 5.5, 5.6)"
  heatmap: {x: COL, y: ROW, episodes: 20}
  book_figure: "5.5, 5.6"
  book_result: "50 trials: over the first 50 episodes TEXPLORE explores the fuel stations, less so in the High Variation world where they cost more; over the final 50 it follows its learned route, visiting the cheap stations."
sweep:
  grid:
    env.params.variation: [low, high]
