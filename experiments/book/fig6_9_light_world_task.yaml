# Book Fig. 6.9 (Section 6.2.2): is the model learned without reward useful for a task? Each
# agent of Fig. 6.8 first explores the continuing Light World for 1000 steps as there
# (intrinsic rewards alone, or random actions), then acts greedily on its learned model with
# the task reward (+10 per room left) and no intrinsic reward for 3000 steps; the measure is
# the external reward of those 3000 steps.
# The book: 30 trials: TEXPLORE-VANIR receives the most reward over the 3000 steps, slightly more than R-MAX and significantly more than the other methods (p < 0.001).
# The two phases are the `phased` explorer: episode 1 (1000 steps) with the method's
# explorer, episodes 2-4 (1000 steps each) greedy; the cumulative reward of the task phase is
# 3 x the mean return of episodes 2-4 (texplore summarize --episodes 2-4).
# Departures [CHOICE]: the task phase is three episodes of 1000 steps, each starting again in
# the first room (the book's runs on for 3000 steps); the env gives its +10 in the first
# phase too, and the models learn it there, where the book "provides" the reward function
# for the second phase (an agent that never left a room in the first phase has not seen the
# reward); sequential and deterministic with 100 UCT rollouts per step (the random agents
# plan too, since the second phase needs it); the code's sensors for every method (as
# fig6_8_light_world_accuracy.yaml says why).
# Here: 10 trials (30 in the book).
# Run: texplore reproduce 6.9 --jobs 2
#      texplore summarize results/fig6_9_light_world_task --episodes 2-4
name: fig6_9_light_world_task
description: "Fig. 6.9: reward on the Light World task after 1000 steps without reward"
env: {name: light_world, params: {sensors: code}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: {name: uct_planner, params: {lambda: 0.05}}
  explorer:
    name: phased
    params:
      explore: {name: vanir, params: {v: 1, n: 5, u: 0, task_reward: replace}}
      explore_episodes: 1
      then: greedy
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 4, max_steps: 1000, seed: 609, output: results/fig6_9_light_world_task}
plot:
  window: 1
  title: "Light World task after 1000 steps of play (book Fig. 6.9)"
  book_figure: "6.9"
  book_result: "30 trials: TEXPLORE-VANIR receives the most reward over the 3000 steps, slightly more than R-MAX and significantly more than the other methods (p < 0.001)."
sweep:
  variants:
    - name: texplore-vanir
    - name: random
      set: {agent.explorer.params.explore: {name: epsilon_greedy, params: {epsilon: 1.0}}}
    - name: competence-progress
      set: {agent.explorer.params.explore: {name: region_curiosity, params: {reward: competence_progress, regions: 16, window: 10, task_reward: replace}}}
    - name: prediction-error
      set: {agent.explorer.params.explore: {name: region_curiosity, params: {reward: prediction_error, regions: 16, window: 10, task_reward: replace}}}
    - name: rmax-reward
      set: {agent.explorer.params.explore: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: replace}}}
    - name: tabular-random
      set:
        agent.model: {name: tabular_model, params: {optimistic: false, self_transitions: true, nbins: [0]}}
        agent.explorer.params.explore: {name: epsilon_greedy, params: {epsilon: 1.0}}
    - name: rmax
      set:
        agent.model: {name: tabular_model, params: {optimistic: false, self_transitions: true, nbins: [0]}}
        agent.explorer.params.explore: {name: vanir, params: {v: 0, n: 0, u: 10, m: 10, unvisited_ends: true, task_reward: replace}}
