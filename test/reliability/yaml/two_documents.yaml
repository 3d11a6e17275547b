# A second document would be ignored; it is refused instead.
env: two_rooms
agent: {model: tabular_model, planner: value_iteration}
experiment: {trials: 1, episodes: 1}
---
experiment: {trials: 1000}
