# Book Fig. 5.4 (Section 5.1.2), the VARIANCE-BONUS curve (Eq. 17, v = 10 times the
# forest's disagreement D(s, a), planned into every simulated step) on Low Variation
# Fuel World, in a file of its own because it costs three to six times the other
# methods per step (0.022-0.039 s against their 0.007 s, docs/results.md; D(s, a) is a
# KL divergence between every pair of trees for each feature, at every simulated step). Same env, agent, seed and counts as fig5_4_fuel_world.yaml,
# so its trials pair with that file's.
# Cost: from its sixth episode on, each episode runs to the 1000-step cap at 22-39 s of
# CPU (1 trial x 10 episodes measured, docs/results.md), so 10 x 300 is about a day of
# CPU, half a day on 2 cores: 10 trials (the floor when the book's 50 do not fit an
# hour) are asked, and not run in full here.
# The book: 50 trials, 300 episodes; TEXPLORE is significantly better than every other
# method on episodes 20-32, 36-45, 68-91 and 96-110 (p < 0.05).
# Run: texplore reproduce 5.4b --jobs 2
name: fig5_4b_fuel_world_variance_bonus
description: "Fig. 5.4: Low Variation Fuel World, VARIANCE-BONUS (v = 10)"
env: {name: fuel_world, params: {variation: low, stochastic: true, seeds: book}}
agent:
  model:
    name: texplore_model
    params:
      learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.2}}
  planner: uct_planner
  explorer: {name: variance_bonus, params: {v: 10}}
architecture: {type: sequential, deterministic: true, rollouts_per_step: 100}
experiment: {trials: 10, episodes: 300, seed: 54, output: results/fig5_4b_fuel_world_variance_bonus}
plot:
  window: 5
  title: "Low Variation Fuel World (book Fig. 5.4)"
  book_figure: "5.4"
  book_result: "50 trials, 300 episodes, 5-episode window: TEXPLORE learns the policy fastest and has the most cumulative reward; significantly better than every other method on episodes 20-32, 36-45, 68-91 and 96-110 (p < 0.05), never significantly worse."
