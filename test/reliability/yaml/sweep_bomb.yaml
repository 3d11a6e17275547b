# A sweep bomb: one value of 123,000 values (built from aliases, within the
# YAML limits) set by every one of 10,000 runs, each of which would hold a copy.
env: two_rooms
agent: {model: tabular_model, planner: value_iteration}
sweep:
  variants:
    - name: big
      set:
        env.params.x:
          - &l0 [x, x, x, x, x, x, x, x, x, x]
          - &l1 [*l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0]
          - &l2 [*l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1]
          - &l3 [*l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2]
          - &l4 [*l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3]
  grid:
    experiment.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    experiment.trials: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    experiment.episodes: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    experiment.max_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
