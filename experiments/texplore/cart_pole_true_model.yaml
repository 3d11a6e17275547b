# Issue 14 item 2's open cause: Cart-Pole's learned agent balances about 800
# steps from episode 11 on and stays there (the target is >= 950 over
# episodes 51-100). This plans with cart_pole.yaml's UCT settings on
# Cart-Pole's true dynamics (the study plugin cart_pole_dynamics: a perfect
# model from the first step), so what it cannot balance is the planner's.
# cart_pole.yaml's 10 trial seeds, 20 episodes.
# Run:
#   texplore sweep experiments/texplore/cart_pole_true_model.yaml --jobs 2 \
#     --plugin-path build/lib/texplore/study-plugins
#   texplore summarize results/cart_pole_true_model --episodes 11-20
name: cart_pole_true_model
env: cart_pole
agent:
  model: cart_pole_dynamics
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 50, nbins: [10]}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 20, seed: 5210, output: results/cart_pole_true_model}
sweep:
  variants:
    - name: nbins_10
    - name: nbins_20
      set: {agent.planner.params.nbins: [20]}
    - name: nbins_10_depth_100
      set: {agent.planner.params.max_depth: 100}
