// The study model steps exactly as the mountain_car env does: on the
// noise-free domain every sampled transition equals the env's, and a model
// built for another domain's shape is refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

#ifndef TEXPLORE_STUDY_PLUGIN_DIR
#error "TEXPLORE_STUDY_PLUGIN_DIR must name the study plugins' folder"
#endif

namespace {

texplore::Runtime::Options with_study_plugins() {
  texplore::Runtime::Options o;
  o.extra_paths.push_back(TEXPLORE_STUDY_PLUGIN_DIR);
  return o;
}

texplore::Runtime& runtime() {
  static texplore::Runtime rt(with_study_plugins());
  return rt;
}

TEST(MountainCarDynamics, StepsAsTheEnvDoes) {
  for (const char* order : {"book", "code"}) {
    for (const char* physics : {"position_update: old_velocity", "position_update: new_velocity",
                                "force: 0.0015, gravity: 0.002, goal_position: 0.5, max_speed: 0.06"}) {
      const std::string params = std::string("{stochastic: false, action_order: ") + order + ", " + physics + "}";
      texplore::CreateRequest env_req;
      env_req.params_yaml = params;
      env_req.seed = 4;
      tx::Object env = runtime().create(TX_KIND_ENV, "mountain_car", env_req);
      tx::EnvRef e(env);
      tx::EnvSpecMirror spec(e.spec());
      texplore::CreateRequest m_req;
      m_req.params_yaml = params;
      m_req.env = spec.c();
      tx::Object model = runtime().create(TX_KIND_MODEL, "mountain_car_dynamics", m_req);
      tx::ModelRef m(model);
      tx::Rng rng(8);
      double s[2], next[2], predicted[2];
      e.reset(5, s);
      int goals = 0;
      for (int t = 0; t < 3000; ++t) {
        const uint32_t a = t % 50 < 25 ? 0 : 1;  // rock back and forth: reaches the goal
        const tx::StepResult r = e.step(a, next);
        double reward = 0;
        bool terminal = false;
        ASSERT_TRUE(m.sample(s, nullptr, 0, a, rng, predicted, reward, terminal));
        ASSERT_EQ(predicted[0], next[0]) << params << " step " << t;
        ASSERT_EQ(predicted[1], next[1]) << params << " step " << t;
        ASSERT_EQ(reward, r.reward);
        ASSERT_EQ(terminal, r.terminated);
        if (r.terminated) ++goals;
        if (r.terminated || r.truncated) e.reset(100 + t, next);
        s[0] = next[0];
        s[1] = next[1];
      }
      EXPECT_GT(goals, 0) << "the walk never reached the goal, so the terminal step was not checked";
    }
  }
}

TEST(MountainCarDynamics, RefusesAnotherDomainsShape) {
  texplore::CreateRequest env_req;
  env_req.params_yaml = "{}";
  tx::Object env = runtime().create(TX_KIND_ENV, "two_rooms", env_req);
  tx::EnvSpecMirror spec(tx::EnvRef(env).spec());
  texplore::CreateRequest m_req;
  m_req.params_yaml = "{}";
  m_req.env = spec.c();
  try {
    runtime().create(TX_KIND_MODEL, "mountain_car_dynamics", m_req);
    FAIL() << "created on two_rooms";
  } catch (const tx::Error& err) {
    EXPECT_NE(std::string(err.what()).find("need POSITION, VELOCITY and 3 actions"), std::string::npos) << err.what();
  }
}

}  // namespace
