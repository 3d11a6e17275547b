# Book Figs. 5.7 and 5.8 (Section 5.2.1): the accuracy of seven model types
# on the simulated car, trained on random experiences and tested on others.
# The book: 50 trials, each model tested on 10,000 random experiences; the
# regression tree forest and the single regression tree predict the next
# state best (not significantly different from each other, p < 0.001 against
# the rest); Gaussian-process regression predicts the reward best (p < 0.001),
# then the regression tree forest. The book gives neither the policy nor the
# training sizes behind "random experiences".
# Here: 10 data sets (the CIs are over them), each drawn with the uniform
# random policy from random starts and targets (targets: random), k = 2 past
# actions as in the book's car runs, training prefixes of 50 to 2000
# experiences, 10,000 test experiences per set as the book; the state error is the
# Euclidean distance between the predicted next state (each continuous
# feature's expected value) and the observed one.
# Run: texplore model-study experiments/book/fig5_7_model_study.yaml
name: fig5_7_model_study
description: "Figs. 5.7-5.8: next-state and reward error of seven model types on the car"
env: {name: vehicle_velocity, params: {targets: random}}
agent:
  history: 2
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: m5_tree}}
experiment: {seed: 57, output: results/fig5_7_model_study}
model_study:
  data_sets: 10
  train_sizes: [50, 100, 200, 500, 1000, 2000]
  test_size: 10000
  episode_steps: 100
  seed: 57
sweep:
  variants:
    - name: regression-tree-forest
    - name: single-regression-tree
      set: {agent.model.params.learner: m5_tree}
    - name: decision-tree-forest
      set: {agent.model.params.learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2, tree: c45_tree}}}
    - name: single-decision-tree
      set: {agent.model.params.learner: c45_tree}
    - name: tabular
      set: {agent.model.params.learner: {name: tabular, params: {nbins: [10]}}}
    - name: kwik-lr
      set: {agent.model.params.learner: kwik_lr}
    - name: gaussian-process
      set: {agent.model.params.learner: {name: gp_regression, params: {fit: true, budget: 400}}}
plot:
  title: "Model accuracy on the car (book Figs. 5.7-5.8)"
  book_figure: "5.7"
  book_result: "50 trials, 10,000 test experiences: the regression tree forest and the single regression tree predict the next state best (p < 0.001), not significantly different from each other; Gaussian-process regression predicts the reward best (p < 0.001), then the regression tree forest."
