# Issue 14 item 5: variants of the book's continuous domains, now that their
# physics are parameters, learned by the same TEXPLORE agents as the book's
# versions (mountain_car.yaml's continuous agent, cart_pole.yaml's agent,
# lazy trees so that long Cart-Pole episodes stay cheap), 10 trials each,
# deterministic mode. Each variant beside its domain's default with the same
# trial seeds.
# Run: texplore sweep experiments/texplore/domain_variants.yaml --jobs 2
#      texplore summarize results/domain_variants --episodes 6-10
#      texplore summarize results/domain_variants --episodes 16-20
name: domain_variants
env: mountain_car
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05, max_depth: 100, nbins: [20], max_depth_value: max_q}}
  explorer: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 10, seed: 522, output: results/domain_variants}
sweep:
  variants:
    - name: mountain_car
    - name: mountain_car_weak_engine
      set: {env: {name: mountain_car, params: {force: 0.0008}}}
    - name: mountain_car_steep_hill
      set: {env: {name: mountain_car, params: {gravity: 0.003}}}
    - name: cart_pole
      set:
        env: cart_pole
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1}}}}
        agent.planner.params: {lambda: 0.05, max_depth: 50, nbins: [10]}
        experiment.episodes: 20
        experiment.seed: 5210
    - name: cart_pole_long_pole
      set:
        env: {name: cart_pole, params: {pole_half_length: 1.0}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1}}}}
        agent.planner.params: {lambda: 0.05, max_depth: 50, nbins: [10]}
        experiment.episodes: 20
        experiment.seed: 5210
    - name: cart_pole_heavy_pole
      set:
        env: {name: cart_pole, params: {pole_mass: 0.5}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: {name: m5_tree, params: {split_recheck: 0.1}}}}
        agent.planner.params: {lambda: 0.05, max_depth: 50, nbins: [10]}
        experiment.episodes: 20
        experiment.seed: 5210
