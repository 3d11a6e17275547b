# Preset: Bayesian DP (Strens 2000), the full method of the book's Secs. 5.1.1-5.1.2:
# a sparse Dirichlet posterior over the discretized domain's transitions
# (dirichlet_model), one model drawn from it per episode (bayesian_dp_like
# picks one of the model's members, each a posterior draw that follows the
# data), planned on by UCT(lambda), greedy on its values. The book gives no
# further settings. The agent block is the preset; the env and experiment
# around it are Two Room, scaled down.
name: bayesian_dp
description: "Bayesian DP: sparse Dirichlet posterior, one sampled model per episode, UCT (Two Room)"
env: two_rooms
agent:
  model: {name: dirichlet_model, params: {members: 20}}
  planner: {name: uct_planner, params: {nbins: [0], max_depth: 50}}
  explorer: bayesian_dp_like
architecture: {type: sequential, deterministic: true, rollouts_per_step: 200}
experiment: {trials: 2, episodes: 20, seed: 512, output: results/presets/bayesian_dp}
