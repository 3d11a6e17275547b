// The study model steps exactly as the mountain_car env does: on the
// noise-free domain every sampled transition equals the env's, also with
// other physics, and a model built for another domain's shape is refused.
#include <gtest/gtest.h>

#include <string>

#include "../study_plugin_testing.hpp"

namespace {

TEST(MountainCarDynamics, StepsAsTheEnvDoes) {
  for (const char* order : {"book", "code"}) {
    for (const char* physics : {"position_update: old_velocity", "position_update: new_velocity",
                                "force: 0.0015, gravity: 0.002, goal_position: 0.5, max_speed: 0.06"}) {
      const std::string params = std::string("{stochastic: false, action_order: ") + order + ", " + physics + "}";
      // Rock back and forth (LEFT, then action 1) so that the walk reaches the goal.
      const int goals = study_testing::expect_steps_as_env(
          "mountain_car", "mountain_car_dynamics", params, [](int t) { return t % 50 < 25 ? 0u : 1u; }, 3000);
      EXPECT_GT(goals, 0) << params << ": the walk never reached the goal, so the terminal step was not checked";
    }
  }
}

TEST(MountainCarDynamics, RefusesAnotherDomainsShape) {
  study_testing::expect_refused_on("two_rooms", "mountain_car_dynamics", "need POSITION, VELOCITY and 3 actions");
}

}  // namespace
