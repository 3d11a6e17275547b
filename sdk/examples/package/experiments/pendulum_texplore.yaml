# TEXPLORE on the pendulum swing-up (package example_pendulums).
# Run: texplore reproduce example_pendulums/pendulum_texplore
name: pendulum_texplore
description: "Pendulum swing-up: TEXPLORE with M5 forests (package example_pendulums)"
env: {name: pendulum_swingup, params: {max_steps: 200}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20, 20]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 3, episodes: 10, seed: 1, output: results/pendulum_texplore}
plot:
  window: 1
  title: "Pendulum swing-up, TEXPLORE"
