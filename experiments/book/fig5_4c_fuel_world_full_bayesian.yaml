# Book Figs. 5.4 and 5.6 (Section 5.1.2): the full Bayesian methods on Low
# Variation Fuel World, with the book's 8 seed experiences: Bayesian DP
# (Strens 2000) and BOSS (Asmuth et al. 2009), both "with a sparse Dirichlet
# prior over the discretized domain" (dirichlet_model, docs/exploration.md).
# The book: 50 trials, 300 episodes, 10 Hz real time; "BOSS and Bayesian DP
# with sparse Dirichlet priors run out of fuel every episode in the first
# 300" (Fig. 5.6: they explore only the start states in the first 50
# episodes). Not given by the book: K, B and the priors (here K = 5, B = 10,
# the model's defaults; Bayesian DP draws from 20 posterior samples), the
# planner's settings (UCT as fig5_4_fuel_world.yaml: 100 rollouts per step,
# deterministic mode instead of 10 Hz). The seeds are fig5_4_fuel_world.yaml's,
# so the curves go beside its TEXPLORE run.
name: fig5_4c_fuel_world_full_bayesian
description: "Figs. 5.4/5.6: Low Variation Fuel World, full Bayesian DP and BOSS (sparse Dirichlet)"
env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
agent:
  model: {name: dirichlet_model, params: {members: 20}}
  planner: {name: uct_planner, params: {nbins: [0]}}
  explorer: bayesian_dp_like
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 54, output: results/fig5_4c_fuel_world_full_bayesian}
plot:
  window: 5
  title: "Low Variation Fuel World: full Bayesian DP and BOSS (book Figs. 5.4, 5.6)"
  book_figure: "5.4"
  book_result: "50 trials, 300 episodes: BOSS and Bayesian DP with sparse Dirichlet priors run out of fuel every episode in the first 300."
sweep:
  variants:
    - name: bayesian-dp
    - name: boss
      set:
        agent.model: {name: dirichlet_model, params: {members: 5, resample_visits: 10}}
        agent.explorer: boss_like
