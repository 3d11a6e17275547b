# Issue 14 item 5: variants of the book's discrete domains, now that their maps,
# station costs and goals are parameters, learned by the book's agents for those
# domains unchanged: Taxi with Fig. 6.1's TEXPLORE-EE (V_min = -10, one C4.5 tree
# per feature, no seeds), Fuel World with Fig. 5.4's TEXPLORE (5 C4.5 trees,
# greedy, the book's 8 seeds). 10 trials each, deterministic mode (100 UCT
# rollouts per step), each variant beside its domain's book version with the
# same trial seeds.
# Run: texplore sweep experiments/texplore/grid_variants.yaml --jobs 2
#      texplore summarize results/grid_variants --episodes 1-50
#      texplore summarize results/grid_variants --episodes last:10
name: grid_variants
env: {name: taxi, params: {seeds: none}}
agent:
  model: {name: texplore_model, params: {learner: c45_tree}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: texplore_ee, params: {v_min: -10}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 50, seed: 61, output: results/grid_variants}
sweep:
  variants:
    - name: taxi
    # A 6 x 6 map: the landmarks in other corners and cells, a two-cell wall
    # across the middle ('-' under COL 2 and 3 of the fifth row) and longer
    # vertical walls: 6,480 state-actions instead of 3,000.
    - name: taxi_6x6
      set:
        env:
          name: taxi
          params:
            seeds: none
            layout: ['R: : | : :G', ' : : | : : ', '    - -    ', ' : : : : : ', ' | : : | : ', ' | : : | : ', 'Y| : : |B: ']
    - name: fuel_world
      set:
        env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
        agent.planner: uct_planner
        agent.explorer: greedy
        experiment.episodes: 100
        experiment.seed: 54
    # The goal moved to the other half of the map, near the lower station row.
    - name: fuel_world_goal_moved
      set:
        env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book, goal: [4, 16]}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
        agent.planner: uct_planner
        agent.explorer: greedy
        experiment.episodes: 100
        experiment.seed: 54
    # A smaller tank refilled more slowly: the agent must refuel on the way.
    - name: fuel_world_small_tank
      set:
        env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book, max_fuel: 30, refuel: 10}}
        agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
        agent.planner: uct_planner
        agent.explorer: greedy
        experiment.episodes: 100
        experiment.seed: 54
