# Preset: SARSA(lambda = 0.9) with replacing traces over tile coding (8
# tilings of 8 tiles per feature), epsilon-greedy 0.1: the book's tile-coding
# comparison for continuous domains (Secs. 5.1.1, 5.2.2). The env and
# experiment around it are Mountain Car, scaled down.
name: sarsa_lambda_tiles
description: "SARSA(lambda 0.9), tile coding 8 x 8, epsilon-greedy 0.1 (Mountain Car)"
env: mountain_car
agent:
  model: null_model
  planner:
    name: q_learning
    params: {algorithm: sarsa, lambda: 0.9, alpha: 0.5, representation: tiles, tilings: 8, tiles: [8]}
  explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 1}
experiment: {trials: 2, episodes: 20, seed: 522, output: results/presets/sarsa_lambda_tiles}
