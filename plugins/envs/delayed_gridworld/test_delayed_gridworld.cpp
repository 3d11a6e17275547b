// Delayed Gridworld through the real ABI, checked against
// docs/domains/delayed_gridworld.md.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "../common/env_testing.hpp"
#include "texplore/conformance.hpp"

TEXPLORE_ENV_CONFORMANCE(DelayedGridworldConformance, "delayed_gridworld", "{}");
TEXPLORE_ENV_CONFORMANCE(DelayedGridworldCodeConformance, "delayed_gridworld",
                         "{delay: 3, placeholder_reward: code, stochastic: false}");

namespace {

using txenv_test::Env;
using Cell = std::pair<int, int>;
constexpr uint32_t N = 0, S = 1, E = 2, W = 3;

Cell cell(const std::vector<double>& o) { return {static_cast<int>(o[0]), static_cast<int>(o[1])}; }

TEST(DelayedGridworld, SpecMatchesDomainsMd) {
  Env env("delayed_gridworld");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "delayed_gridworld");
  ASSERT_EQ(s.num_features(), 2u);
  EXPECT_EQ(s.features[0].name, "ROW");
  EXPECT_EQ(s.features[0].max, 5);
  EXPECT_EQ(s.features[1].name, "COL");
  EXPECT_EQ(s.features[1].max, 10);
  EXPECT_TRUE(s.features[0].is_integer && s.features[1].is_integer);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"NORTH", "SOUTH", "EAST", "WEST"}));
  EXPECT_EQ(s.reward_min, -1);
  EXPECT_EQ(s.reward_max, 0);
  EXPECT_EQ(s.discount, 0.99);
  EXPECT_EQ(s.max_steps, 1000u);
  EXPECT_TRUE(s.episodic);
}

TEST(DelayedGridworld, ActionTakesEffectExactlyTwoStepsLate) {
  Env env("delayed_gridworld", "{stochastic: false, start: [2, 8]}");
  env.reset(1);
  const uint32_t actions[] = {N, W, S, E, E, W, W};
  const Cell after[] = {{2, 8}, {2, 8}, {3, 8}, {3, 7}, {2, 7}, {2, 8}, {2, 9}};
  for (int t = 0; t < 7; ++t) {
    const tx::StepResult r = env.step(actions[t]);
    EXPECT_EQ(cell(env.obs), after[t]) << "step " << t + 1;
    EXPECT_EQ(r.reward, -1) << "book: -1 on every step, placeholders included";
    EXPECT_FALSE(r.terminated);
  }
}

TEST(DelayedGridworld, CodePlaceholderRewardIsZero) {
  Env env("delayed_gridworld", "{stochastic: false, start: [2, 8], placeholder_reward: code}");
  env.reset(1);
  const double expected[] = {0, 0, -1, -1, -1};
  for (double e : expected) EXPECT_EQ(env.step(W).reward, e);
  EXPECT_EQ(cell(env.obs), Cell(2, 5));  // three WEST moves executed: 8 -> 5 (the doorway)
}

TEST(DelayedGridworld, DelayParameter) {
  for (uint32_t d : {0u, 1u, 3u, 5u}) {
    Env env("delayed_gridworld",
            "{stochastic: false, start: [0, 10], delay: " + std::to_string(d) + "}");
    env.reset(1);
    for (uint32_t t = 1; t <= d + 2; ++t) {
      env.step(N);
      // Position after t steps: t - d NORTH moves executed.
      const int moved = t > d ? static_cast<int>(t - d) : 0;
      EXPECT_EQ(cell(env.obs), Cell(moved, 10)) << "delay " << d << " step " << t;
    }
  }
}

TEST(DelayedGridworld, ReachingTheGoalWithADelayedAction) {
  Env env("delayed_gridworld", "{stochastic: false, start: [2, 1]}");
  env.reset(1);
  EXPECT_FALSE(env.step(S).terminated);  // placeholder
  EXPECT_FALSE(env.step(N).terminated);  // placeholder
  const tx::StepResult r = env.step(N);  // executes SOUTH: into the goal
  EXPECT_EQ(cell(env.obs), Cell(1, 1));
  EXPECT_EQ(r.reward, 0);
  EXPECT_TRUE(r.terminated);
}

TEST(DelayedGridworld, ResetDiscardsPendingActions) {
  Env env("delayed_gridworld", "{stochastic: false, start: [2, 8]}");
  env.reset(1);
  env.step(N);
  env.step(N);
  env.reset(2);
  env.step(S);
  env.step(S);
  EXPECT_EQ(cell(env.obs), Cell(2, 8));  // the NORTHs of the last episode are gone
  env.step(S);
  EXPECT_EQ(cell(env.obs), Cell(1, 8));
}

TEST(DelayedGridworld, CopyCarriesTheQueue) {
  Env env("delayed_gridworld", "{stochastic: false, start: [2, 8]}");
  env.reset(1);
  env.step(N);
  env.step(W);
  tx::Object copy = env.obj;
  tx::EnvRef c(copy);
  std::vector<double> obs(2);
  c.step(S, obs.data());
  EXPECT_EQ(cell(obs), Cell(3, 8));  // the copy executes the original's queued NORTH
  c.step(S, obs.data());
  EXPECT_EQ(cell(obs), Cell(3, 7));  // then its WEST
  env.step(E);
  EXPECT_EQ(cell(env.obs), Cell(3, 8));
}

TEST(DelayedGridworld, NoiseActsOnTheExecutedAction) {
  Env env("delayed_gridworld", "{start: [2, 2]}");
  std::map<Cell, int> counts;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i));
    env.step(E);
    env.step(E);
    EXPECT_EQ(cell(env.obs), Cell(2, 2));
    env.step(E);
    ++counts[cell(env.obs)];
  }
  EXPECT_NEAR(counts[Cell(2, 3)] / double(kN), 0.8, 0.01);
  EXPECT_NEAR(counts[Cell(3, 2)] / double(kN), 0.1, 0.01);
  EXPECT_NEAR(counts[Cell(1, 2)] / double(kN), 0.1, 0.01);
  EXPECT_EQ(counts[Cell(2, 3)] + counts[Cell(3, 2)] + counts[Cell(1, 2)], kN);
}

TEST(DelayedGridworld, SeedsCarryTheQueueAsHistory) {
  for (uint32_t d : {2u, 3u}) {
    Env env("delayed_gridworld", "{delay: " + std::to_string(d) + "}");
    const auto seeds = env.seeds();
    ASSERT_EQ(seeds.size(), 2u);
    EXPECT_EQ(seeds[0].state, (std::vector<double>{2, 1}));
    EXPECT_EQ(seeds[0].action, S);
    EXPECT_EQ(seeds[0].history, std::vector<uint32_t>(d, S));
    EXPECT_EQ(seeds[0].next_state, (std::vector<double>{1, 1}));
    EXPECT_EQ(seeds[0].reward, 0);
    EXPECT_TRUE(seeds[0].terminal);
    EXPECT_EQ(seeds[1].state, (std::vector<double>{2, 6}));
    EXPECT_EQ(seeds[1].action, W);
    EXPECT_EQ(seeds[1].history, std::vector<uint32_t>(d, W));
    EXPECT_EQ(seeds[1].next_state, (std::vector<double>{2, 5}));
    EXPECT_EQ(seeds[1].reward, -1);
    EXPECT_FALSE(seeds[1].terminal);
  }
  EXPECT_EQ(Env("delayed_gridworld", "{seeds: code}").seeds().size(), 2u);
  EXPECT_TRUE(Env("delayed_gridworld", "{seeds: none}").seeds().empty());
}

TEST(DelayedGridworld, BadParametersAreRefused) {
  txenv_test::expect_refused("delayed_gridworld", "{delay: -1}", "delay");
  txenv_test::expect_refused("delayed_gridworld", "{delay: 65}", "delay");
  txenv_test::expect_refused("delayed_gridworld", "{delay: 1.5}", "delay");
  txenv_test::expect_refused("delayed_gridworld", "{placeholder_reward: -1}", "placeholder_reward");
  txenv_test::expect_refused("delayed_gridworld", "{seeds: two}", "seeds");
  txenv_test::expect_refused("delayed_gridworld", "{start: [3, 5]}", "start");
}

}  // namespace
