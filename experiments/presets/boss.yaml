# Preset: BOSS (Asmuth et al. 2009), the full method of the book's Secs. 5.1.1-5.1.2:
# K = 5 models drawn from a sparse Dirichlet posterior over the discretized
# domain's transitions (dirichlet_model), all drawn again whenever a
# state-action reaches B = 10 visits, merged optimistically (boss_like: the
# planner plans over K x |A| actions, each action taken in the model that
# values it most), planned on by UCT(lambda), greedy. The book gives no
# further settings. The agent block is the preset; the env and experiment
# around it are Two Room, scaled down.
name: boss
description: "BOSS: K = 5 posterior samples resampled at B = 10, optimistic merge, UCT (Two Room)"
env: two_rooms
agent:
  model: {name: dirichlet_model, params: {members: 5, resample_visits: 10}}
  planner: {name: uct_planner, params: {nbins: [0], max_depth: 50}}
  explorer: boss_like
architecture: {type: sequential, deterministic: true, rollouts_per_step: 200}
experiment: {trials: 2, episodes: 20, seed: 513, output: results/presets/boss}
