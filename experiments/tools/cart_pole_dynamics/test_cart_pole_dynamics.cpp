// The study model steps exactly as the cart_pole env does: on the noise-free
// domain every sampled transition equals the env's, also with other physics,
// and a model built for another domain's shape is refused.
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

TEST(CartPoleDynamics, StepsAsTheEnvDoes) {
  for (const char* physics : {"fail_reward: book", "fail_reward: code",
                              "pole_half_length: 1.0, pole_mass: 0.3, force: 7, tau: 0.01"}) {
    const std::string params = std::string("{stochastic: false, ") + physics + "}";
    texplore::CreateRequest env_req;
    env_req.params_yaml = params;
    tx::Object env = runtime().create(TX_KIND_ENV, "cart_pole", env_req);
    tx::EnvRef e(env);
    tx::EnvSpecMirror spec(e.spec());
    texplore::CreateRequest m_req;
    m_req.params_yaml = params;
    m_req.env = spec.c();
    tx::Object model = runtime().create(TX_KIND_MODEL, "cart_pole_dynamics", m_req);
    tx::ModelRef m(model);
    tx::Rng rng(8), actions(2);
    double s[4], next[4], predicted[4];
    e.reset(5, s);
    int failures = 0;
    for (int t = 0; t < 3000; ++t) {
      const uint32_t a = actions.index(2);
      const tx::StepResult r = e.step(a, next);
      double reward = 0;
      bool terminal = false;
      ASSERT_TRUE(m.sample(s, nullptr, 0, a, rng, predicted, reward, terminal));
      for (int i = 0; i < 4; ++i) ASSERT_EQ(predicted[i], next[i]) << params << " step " << t << " feature " << i;
      ASSERT_EQ(reward, r.reward);
      ASSERT_EQ(terminal, r.terminated);
      failures += r.terminated;
      if (r.terminated || r.truncated) e.reset(100 + t, next);
      std::copy(next, next + 4, s);
    }
    EXPECT_GT(failures, 0) << "random pushes never failed, so the terminal step was not checked";
  }
}

TEST(CartPoleDynamics, RefusesAnotherDomainsShape) {
  texplore::CreateRequest env_req;
  env_req.params_yaml = "{}";
  tx::Object env = runtime().create(TX_KIND_ENV, "mountain_car", env_req);
  tx::EnvSpecMirror spec(tx::EnvRef(env).spec());
  texplore::CreateRequest m_req;
  m_req.params_yaml = "{}";
  m_req.env = spec.c();
  try {
    runtime().create(TX_KIND_MODEL, "cart_pole_dynamics", m_req);
    FAIL() << "created on mountain_car";
  } catch (const tx::Error& err) {
    EXPECT_NE(std::string(err.what()).find("need its 4 features and 2 actions"), std::string::npos) << err.what();
  }
}

}  // namespace
