// Tests of the study plugins (experiments/tools): a runtime that sees the
// study-plugins folder, and the check every true-dynamics model must pass,
// that it steps exactly as its env does on the noise-free domain.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

#ifndef TEXPLORE_STUDY_PLUGIN_DIR
#error "TEXPLORE_STUDY_PLUGIN_DIR must name the study plugins' folder"
#endif

namespace study_testing {

inline texplore::Runtime::Options with_study_plugins() {
  texplore::Runtime::Options o;
  o.extra_paths.push_back(TEXPLORE_STUDY_PLUGIN_DIR);
  return o;
}

inline texplore::Runtime& runtime() {
  static texplore::Runtime rt(with_study_plugins());
  return rt;
}

// Walks `env` (created with `params`) for `steps` steps with `choose(t)`,
// asking `model` (created with the same params) for each transition first:
// next state, reward and terminal must equal the env's exactly. Returns the
// terminal steps seen, so a caller can check the walk reached one.
inline int expect_steps_as_env(const std::string& env, const std::string& model, const std::string& params,
                               const std::function<uint32_t(int)>& choose, int steps) {
  texplore::CreateRequest env_req;
  env_req.params_yaml = params;
  env_req.seed = 4;
  tx::Object e_obj = runtime().create(TX_KIND_ENV, env, env_req);
  tx::EnvRef e(e_obj);
  tx::EnvSpecMirror spec(e.spec());
  texplore::CreateRequest m_req;
  m_req.params_yaml = params;
  m_req.env = spec.c();
  tx::Object m_obj = runtime().create(TX_KIND_MODEL, model, m_req);
  tx::ModelRef m(m_obj);
  const uint32_t n = spec.spec().num_features();
  std::vector<double> s(n), next(n), predicted(n);
  tx::Rng rng(8);
  e.reset(5, s.data());
  int terminals = 0;
  for (int t = 0; t < steps; ++t) {
    const uint32_t a = choose(t);
    const tx::StepResult r = e.step(a, next.data());
    double reward = 0;
    bool terminal = false;
    EXPECT_TRUE(m.sample(s.data(), nullptr, 0, a, rng, predicted.data(), reward, terminal));
    EXPECT_EQ(predicted, next) << params << " step " << t;
    EXPECT_EQ(reward, r.reward) << params << " step " << t;
    EXPECT_EQ(terminal, r.terminated) << params << " step " << t;
    if (predicted != next) return terminals;
    terminals += r.terminated;
    if (r.terminated || r.truncated) e.reset(100 + static_cast<uint64_t>(t), next.data());
    s = next;
  }
  return terminals;
}

// Creating `model` on `env` is refused with a message containing `why`.
inline void expect_refused_on(const std::string& env, const std::string& model, const std::string& why) {
  texplore::CreateRequest env_req;
  env_req.params_yaml = "{}";
  tx::Object e_obj = runtime().create(TX_KIND_ENV, env, env_req);
  tx::EnvSpecMirror spec(tx::EnvRef(e_obj).spec());
  texplore::CreateRequest m_req;
  m_req.params_yaml = "{}";
  m_req.env = spec.c();
  try {
    runtime().create(TX_KIND_MODEL, model, m_req);
    ADD_FAILURE() << model << " created on " << env;
  } catch (const tx::Error& err) {
    EXPECT_NE(std::string(err.what()).find(why), std::string::npos) << err.what();
  }
}

}  // namespace study_testing
