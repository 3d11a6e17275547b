# Preset: TEXPLORE-EE (book Sec. 6.1, Alg. 6.1): a single C4.5 tree per feature, an exploit
# and an explore value function planned by UCT, exploring while the exploit policy's value
# is below V_min = -10 (the book's Taxi threshold). The agent block is the preset; the env
# and experiment around it are Sec. 6.1.2's Taxi without seeds, scaled down (the book: 30
# trials, 200 episodes).
name: texplore_ee
description: "TEXPLORE-EE, V_min = -10, single tree per feature (Taxi)"
env: taxi
agent:
  model: {name: texplore_model, params: {learner: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: texplore_ee, params: {v_min: -10}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 2, episodes: 20, seed: 612, output: results/presets/texplore_ee}
