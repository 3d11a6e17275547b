# Issue 14 item 1: what separates Continuous TEXPLORE on Mountain Car from the
# book's near-optimal-after-3-episodes (Fig. 5.10)? The settings of
# mountain_car.yaml's continuous run (M5 forests, UCT on 20 bins, max_depth
# 100 bootstrapped from max_a Q, 100 rollouts per step, deterministic), 30
# trials (the book's count) x 10 episodes, one change per variant:
#   base            as mountain_car.yaml
#   terminal_c45    the terminal flag learned by a C4.5 forest (a 0/1 class)
#                   instead of M5 regression on 0/1
#   terminal_threshold  terminal when the predicted probability >= 0.5
#                   instead of a draw
#   nbins_10, nbins_40  the value discretization
#   rollouts_300    three times the planning budget
#   depth_200       longer rollouts
# The optimum: -47.97 per episode (build/bin/mountain_car_optimum).
name: mountain_car_study
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 30, episodes: 10, seed: 522, output: results/mountain_car_study}
sweep:
  variants:
    - name: base
    - name: terminal_c45
      set:
        agent.model.params.terminal_learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}
    - name: terminal_threshold
      set: {agent.model.params.terminal_mode: threshold}
    - name: nbins_10
      set: {agent.planner.params.nbins: [10]}
    - name: nbins_40
      set: {agent.planner.params.nbins: [40]}
    - name: rollouts_300
      set: {architecture.rollouts_per_step: 300}
    - name: depth_200
      set: {agent.planner.params.max_depth: 200}
