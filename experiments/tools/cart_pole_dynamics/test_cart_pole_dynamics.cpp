// The study model steps exactly as the cart_pole env does: on the noise-free
// domain every sampled transition equals the env's, also with other physics,
// and a model built for another domain's shape is refused.
#include <gtest/gtest.h>

#include <string>

#include "../study_plugin_testing.hpp"

namespace {

TEST(CartPoleDynamics, StepsAsTheEnvDoes) {
  for (const char* physics : {"fail_reward: book", "fail_reward: code",
                              "pole_half_length: 1.0, pole_mass: 0.3, force: 7, tau: 0.01"}) {
    const std::string params = std::string("{stochastic: false, ") + physics + "}";
    tx::Rng actions(2);
    const int failures = study_testing::expect_steps_as_env(
        "cart_pole", "cart_pole_dynamics", params, [&](int) { return actions.index(2); }, 3000);
    EXPECT_GT(failures, 0) << params << ": random pushes never failed, so the terminal step was not checked";
  }
}

TEST(CartPoleDynamics, RefusesAnotherDomainsShape) {
  study_testing::expect_refused_on("mountain_car", "cart_pole_dynamics", "need its 4 features and 2 actions");
}

}  // namespace
