// The step result of a goal-reaching task: the step that reaches the goal
// pays goal_reward and ends the episode, every other step pays step_reward.
// Several envs (the grid worlds, Mountain Car) wrote this same if/else.
// Header-only, SDK headers only; not a plugin.
#pragma once

#include "texplore/sdk.hpp"

namespace txenv {

inline tx::StepResult goal_step(bool at_goal, double goal_reward, double step_reward) {
  tx::StepResult r;
  r.reward = at_goal ? goal_reward : step_reward;
  r.terminated = at_goal;
  return r;
}

}  // namespace txenv
