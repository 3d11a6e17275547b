# Preset: tabular Q-learning with epsilon-greedy exploration (the book's
# comparison in Secs. 6.1-6.4: epsilon = 0.1), learning from the real
# experience alone (null_model: nothing is planned). The agent block is the
# preset; the env and experiment around it are Sec. 6.1.2's Taxi, scaled down.
name: q_learning
description: "Q-learning, table, epsilon-greedy 0.1 (Taxi)"
env: taxi
agent:
  model: null_model
  planner: {name: q_learning, params: {alpha: 0.3, nbins: [0]}}
  explorer: {name: epsilon_greedy, params: {epsilon: 0.1}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 1}
experiment: {trials: 2, episodes: 50, seed: 611, output: results/presets/q_learning}
