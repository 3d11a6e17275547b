// Tests of the chain_walk plugin: the SDK's conformance suite (what every
// environment must satisfy) plus the behaviour specific to this task. The
// plugin is loaded through the real ABI, as the host loads it.
#include <gtest/gtest.h>

#include <vector>

#include "texplore/conformance.hpp"

TEXPLORE_ENV_CONFORMANCE(ChainWalkConformance, "chain_walk", "{}");
TEXPLORE_ENV_CONFORMANCE(ChainWalkLongSlipperyConformance, "chain_walk",
                         "{length: 12, slip: 0.5, max_steps: 50}");
// A built-in model (from the host's plugin folder) learns from the chain.
TEXPLORE_MODEL_CONFORMANCE(TabularModelOnChainWalk, "tabular_model", "{}", "chain_walk", "{}", 0);

namespace {

tx::Object make(const std::string& yaml) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = 1;
  return texplore::conformance::runtime().create(TX_KIND_ENV, "chain_walk", req);
}

constexpr uint32_t kForward = 0, kReturn = 1;

TEST(ChainWalk, WithoutSlipForwardReachesTheEndAndPaysThere) {
  tx::Object env = make("{length: 5, slip: 0}");
  tx::EnvRef e(env);
  double obs = -1;
  e.reset(1, &obs);
  EXPECT_EQ(obs, 0);
  for (int i = 1; i <= 4; ++i) {
    const tx::StepResult r = e.step(kForward, &obs);
    EXPECT_EQ(obs, i);
    EXPECT_EQ(r.reward, 0);
    EXPECT_FALSE(r.terminated);
  }
  for (int i = 0; i < 3; ++i) {
    const tx::StepResult r = e.step(kForward, &obs);
    EXPECT_EQ(obs, 4) << "the last state loops on 'forward'";
    EXPECT_EQ(r.reward, 10);
  }
  const tx::StepResult r = e.step(kReturn, &obs);
  EXPECT_EQ(obs, 0);
  EXPECT_EQ(r.reward, 2);
}

TEST(ChainWalk, FullSlipSwapsTheActions) {
  tx::Object env = make("{slip: 1, goal_reward: 7, return_reward: 3}");
  tx::EnvRef e(env);
  double obs = -1;
  e.reset(1, &obs);
  tx::StepResult r = e.step(kForward, &obs);  // applied as 'return'
  EXPECT_EQ(obs, 0);
  EXPECT_EQ(r.reward, 3);
  r = e.step(kReturn, &obs);  // applied as 'forward'
  EXPECT_EQ(obs, 1);
  EXPECT_EQ(r.reward, 0);
}

TEST(ChainWalk, SlipHappensAtItsRate) {
  tx::Object env = make("{slip: 0.2, max_steps: 0}");
  tx::EnvRef e(env);
  double obs = 0;
  e.reset(42, &obs);
  // From state 0, 'return' keeps the agent in 0 unless it slips to state 1.
  int slips = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    e.step(kReturn, &obs);
    if (obs == 1) {
      ++slips;
      e.step(kReturn, &obs);  // back to 0 (or, slipping again, to 2: then return again)
      while (obs != 0) e.step(kReturn, &obs);
    }
  }
  // 4000 Bernoulli(0.2) trials: mean 800, sd ~25; +-150 cannot flake.
  EXPECT_NEAR(slips, 800, 150);
}

TEST(ChainWalk, TruncatesAtMaxSteps) {
  tx::Object env = make("{max_steps: 3}");
  tx::EnvRef e(env);
  double obs = 0;
  e.reset(1, &obs);
  EXPECT_FALSE(e.step(kForward, &obs).truncated);
  EXPECT_FALSE(e.step(kForward, &obs).truncated);
  const tx::StepResult r = e.step(kForward, &obs);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated) << "the chain is a continuing task";
}

TEST(ChainWalk, SpecFollowsTheParameters) {
  tx::Object env = make("{length: 9, goal_reward: 4, return_reward: -1, max_steps: 77}");
  const tx::EnvSpec s = tx::EnvRef(env).spec();
  EXPECT_EQ(s.name, "chain_walk") << "the SDK names a spec left unnamed after the plugin";
  EXPECT_EQ(s.max_steps, 77u);
  ASSERT_EQ(s.num_features(), 1u);
  EXPECT_EQ(s.features[0].max, 8);
  EXPECT_TRUE(s.features[0].is_integer);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"forward", "return"}));
  EXPECT_EQ(s.reward_min, -1);
  EXPECT_EQ(s.reward_max, 4);
  EXPECT_FALSE(s.episodic);
}

TEST(ChainWalk, DeclaresTheIdItsPrefixGives) {
  const texplore::PluginInfo* info = texplore::conformance::require_plugin(TX_KIND_ENV, "chain_walk");
  ASSERT_NE(info, nullptr);
  // texplore_add_plugin(... ID_PREFIX com.example) => <prefix>.<kind>.<name>.
  EXPECT_EQ(info->id, "com.example.env.chain_walk");
  EXPECT_TRUE(info->features.empty()) << "no real-time mode, so no feature";
}

TEST(ChainWalk, RefusesAChainOfOneState) {
  try {
    tx::Object env = make("{length: 1}");
    FAIL() << "accepted length 1";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("length"), std::string::npos) << e.what();
  }
}

}  // namespace
