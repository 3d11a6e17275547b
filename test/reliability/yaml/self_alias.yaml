# A node that contains an alias of itself: a cycle, which a tree cannot hold.
env: two_rooms
agent: {model: tabular_model, planner: value_iteration}
experiment: {trials: 1, episodes: 1}
description: &a [*a]
