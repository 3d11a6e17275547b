# Book Fig. 6.11 (Section 6.2.2): the Light World task with the intrinsic rewards added to the
# task's (+10 per room left, 0 otherwise) from the first step, for 3000 steps; the measure is
# the cumulative external reward of those steps (texplore summarize: the mean return of the
# one 3000-step episode). Where Fig. 6.9 separates play and task, here each method explores
# and exploits at once.
# The book: 30 trials: TEXPLORE-VANIR receives significantly more reward than the other methods (p < 0.001), followed by R-MAX; the agent using only the external reward performs very poorly.
# Methods: Fig. 6.8's, each with task_reward: add, except that the two random agents are
# replaced, as the book does, by an agent acting greedily on the external reward alone and
# one choosing by Boltzmann (soft-max) exploration at tau = 0.2. TEXPLORE-VANIR v = 1, n = 5;
# Competence Progress and Prediction Error with 16 random regions and windows of 10 (not
# given in the book); the R-MAX-style reward u = 10 while visits < m = 10, on TEXPLORE's
# forest and on the tabular model (R-MAX).
# Departures [CHOICE]: the reward counted is the env's return, which is the external reward
# alone (the intrinsic rewards are planned on, never returned); the external-only and
# Boltzmann agents use TEXPLORE's forest (the book does not say their model); sequential and
# deterministic with 100 UCT rollouts per step, not RTMBA at 2.5 actions/s; the code's light
# sensors for every method (as fig6_8_light_world_accuracy.yaml says why).
# Here: 10 trials (30 in the book) x 3000 steps.
# Run: texplore reproduce 6.11 --jobs 2
name: fig6_11_light_world_intrinsic_task
description: "Fig. 6.11: Light World task reward with the intrinsic rewards added, 3000 steps"
env: {name: light_world, params: {sensors: code}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer: {name: vanir, params: {v: 1, n: 5, u: 0, task_reward: add}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 1, max_steps: 3000, seed: 611, output: results/fig6_11_light_world_intrinsic_task}
plot:
  window: 1
  title: "Light World task with intrinsic rewards added (book Fig. 6.11)"
  book_figure: "6.11"
  book_result: "30 trials, 3000 steps: TEXPLORE-VANIR receives significantly more reward than the others (p < 0.001), followed by R-MAX; external rewards alone perform very poorly."
sweep:
  variants:
    - name: texplore-vanir
    - name: external-only
      set: {agent.explorer: greedy}
    - name: boltzmann
      set: {agent.explorer: {name: boltzmann, params: {tau: 0.2}}}
    - name: competence-progress
      set: {agent.explorer: {name: region_curiosity, params: {reward: competence_progress, regions: 16, window: 10, task_reward: add}}}
    - name: prediction-error
      set: {agent.explorer: {name: region_curiosity, params: {reward: prediction_error, regions: 16, window: 10, task_reward: add}}}
    - name: rmax-reward
      set: {agent.explorer: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: add}}}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {optimistic: false, self_transitions: true, nbins: [0]}}
        agent.explorer: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: add}}
