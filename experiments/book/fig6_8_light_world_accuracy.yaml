# Book Fig. 6.8 (Section 6.2.2): the accuracy of each agent's model of the continuing Light
# World as it explores for 1000 steps without external reward: the mean variational
# distance between the model's and the domain's next-state distributions over 5000
# state-actions drawn at random (the same for every method of a trial), after every 25 steps
# (experiment.model_accuracy).
# The book: 30 trials: TEXPLORE-VANIR learns the most accurate model (p < 0.025), then R-MAX; R-MAX-style rewards on TEXPLORE's model do worse than random actions; Prediction Error does poorly.
# Methods (the book's list): TEXPLORE-VANIR (v = 1, n = 5, no task reward); random actions;
# Competence Progress and Prediction Error (R-IAC-like: 16 random regions, windows of 10;
# neither given in the book); R-MAX-style reward on TEXPLORE's model (terminal u = 10 while
# visits < m = 10); random actions with a tabular model; R-MAX (the tabular model with the
# same R-MAX-style reward). The tabular model predicts self-transitions for unvisited
# state-actions (as the book's); it is planned on by UCT like the rest, since value
# iteration over every discretized Light World state is far too large [CHOICE].
# Departures [CHOICE]: sequential and deterministic with 100 UCT rollouts per step, not
# RTMBA at 2.5 actions/s (the measure needs the model between steps; every run repeats);
# the code's light sensors (10 - d, whole numbers) for every method, because the tabular
# model's cells of the book's sensors (21 values each) overflow its 64-bit keys (trees are
# unchanged by the linear rescaling; VANIR's novelty normalises each feature by its range).
# Here: 10 trials (30 in the book) x 1000 steps.
# Run: texplore reproduce 6.8 --jobs 2
#      texplore summarize results/fig6_8_light_world_accuracy   (the model accuracy table)
name: fig6_8_light_world_accuracy
description: "Fig. 6.8: model accuracy on Light World without external reward"
env: {name: light_world, params: {sensors: code}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 1, n: 5, u: 0, task_reward: replace}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment:
  trials: 10
  episodes: 1
  max_steps: 1000
  seed: 608
  model_accuracy: {every: 25, samples: 5000}
  output: results/fig6_8_light_world_accuracy
plot:
  window: 1
  title: "Light World without reward: model accuracy (book Fig. 6.8)"
  book_figure: "6.8"
  book_result: "30 trials: TEXPLORE-VANIR learns the most accurate model (p < 0.025), then R-MAX; R-MAX-style rewards on TEXPLORE's model do worse than random actions; Prediction Error does poorly."
sweep:
  variants:
    - name: texplore-vanir
    - name: random
      set: {agent.explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}, architecture.rollouts_per_step: 1}
    - name: competence-progress
      set: {agent.explorer: {name: region_curiosity, params: {reward: competence_progress, regions: 16, window: 10, task_reward: replace}}}
    - name: prediction-error
      set: {agent.explorer: {name: region_curiosity, params: {reward: prediction_error, regions: 16, window: 10, task_reward: replace}}}
    - name: rmax-reward
      set: {agent.explorer: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: replace}}}
    - name: tabular-random
      set:
        agent.model: {name: tabular_model, params: {optimistic: false, self_transitions: true, nbins: [0]}}
        agent.explorer: {name: epsilon_greedy, params: {epsilon: 1.0}}
        architecture.rollouts_per_step: 1
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {optimistic: false, self_transitions: true, nbins: [0]}}
        agent.explorer: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: replace}}
    # Not the book's: VANIR's novelty reward alone (v = 0), to separate the two rewards
    # (docs/results.md: with v = 1 the agent is held by disagreement at noisy transitions).
    - name: texplore-vanir-novelty-only
      set: {agent.explorer: {name: vanir, params: {v: 0, n: 5, u: 0, task_reward: replace}}}
