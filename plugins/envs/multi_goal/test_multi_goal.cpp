// Multi-Goal through the real ABI, checked against docs/domains/multi_goal.md.
#include <gtest/gtest.h>

#include <utility>

#include "../common/env_testing.hpp"
#include "texplore/conformance.hpp"

TEXPLORE_ENV_CONFORMANCE(MultiGoalConformance, "multi_goal", "{}");

namespace {

using txenv_test::Env;
using Cell = std::pair<int, int>;
constexpr uint32_t N = 0, S = 1, W = 3;

Cell cell(const std::vector<double>& o) { return {static_cast<int>(o[0]), static_cast<int>(o[1])}; }

TEST(MultiGoal, SpecMatchesDomainsMd) {
  Env env("multi_goal");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "multi_goal");
  ASSERT_EQ(s.num_features(), 2u);
  EXPECT_EQ(s.features[0].name, "ROW");
  EXPECT_EQ(s.features[0].max, 5);
  EXPECT_EQ(s.features[1].name, "COL");
  EXPECT_EQ(s.features[1].max, 10);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"NORTH", "SOUTH", "EAST", "WEST"}));
  EXPECT_EQ(s.reward_min, -1);
  EXPECT_EQ(s.reward_max, 0);
  EXPECT_EQ(s.discount, 0.99);
  EXPECT_EQ(s.max_steps, 1000u);
}

TEST(MultiGoal, ActiveGoalIsDrawnFiftyFiftyEachEpisode) {
  Env env("multi_goal", "{stochastic: false, start: [2, 1]}");
  int g_active = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i));
    const tx::StepResult r = env.step(S);  // into G = (1, 1)
    ASSERT_EQ(cell(env.obs), Cell(1, 1));
    if (r.terminated) {
      EXPECT_EQ(r.reward, 0);
      ++g_active;
    } else {
      EXPECT_EQ(r.reward, -1);  // the inactive goal is an ordinary cell
      tx::StepResult r2;
      for (int k = 0; k < 3; ++k) r2 = env.step(N);  // up to g2 = (4, 1)
      EXPECT_EQ(cell(env.obs), Cell(4, 1));
      EXPECT_TRUE(r2.terminated);
      EXPECT_EQ(r2.reward, 0);
    }
  }
  EXPECT_NEAR(g_active / double(kN), 0.5, 0.01);
}

TEST(MultiGoal, ForcedGoals) {
  Env g2("multi_goal", "{stochastic: false, start: [3, 1], goal: g2}");
  g2.reset(1);
  tx::StepResult r = g2.step(N);
  EXPECT_EQ(cell(g2.obs), Cell(4, 1));
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 0);
  Env g("multi_goal", "{stochastic: false, start: [3, 1], goal: G}");
  g.reset(1);
  r = g.step(N);
  EXPECT_EQ(cell(g.obs), Cell(4, 1));
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.reward, -1);
  r = g.step(S);
  r = g.step(S);
  r = g.step(S);
  EXPECT_EQ(cell(g.obs), Cell(1, 1));
  EXPECT_TRUE(r.terminated);
}

TEST(MultiGoal, NoDelay) {
  Env env("multi_goal", "{stochastic: false, start: [2, 8]}");
  env.reset(1);
  env.step(W);
  EXPECT_EQ(cell(env.obs), Cell(2, 7));
}

TEST(MultiGoal, SameSeedSameGoal) {
  Env a("multi_goal", "{stochastic: false, start: [2, 1]}"), b("multi_goal", "{stochastic: false, start: [2, 1]}");
  for (uint64_t s = 0; s < 50; ++s) {
    a.reset(s);
    b.reset(s);
    EXPECT_EQ(a.step(S).terminated, b.step(S).terminated);
  }
}

TEST(MultiGoal, Seeds) {
  EXPECT_TRUE(Env("multi_goal").seeds().empty());
  EXPECT_TRUE(Env("multi_goal", "{seeds: none}").seeds().empty());
  const auto seeds = Env("multi_goal", "{seeds: code}").seeds();
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[0].state, (std::vector<double>{2, 1}));
  EXPECT_EQ(seeds[0].action, S);
  EXPECT_EQ(seeds[0].next_state, (std::vector<double>{1, 1}));
  EXPECT_TRUE(seeds[0].terminal);
  EXPECT_EQ(seeds[0].reward, 0);
  EXPECT_EQ(seeds[1].state, (std::vector<double>{3, 1}));
  EXPECT_EQ(seeds[1].action, N);
  EXPECT_EQ(seeds[1].next_state, (std::vector<double>{4, 1}));
  EXPECT_TRUE(seeds[1].terminal);
  EXPECT_EQ(seeds[1].reward, 0);
  EXPECT_EQ(seeds[2].state, (std::vector<double>{2, 6}));
  EXPECT_EQ(seeds[2].action, W);
  EXPECT_EQ(seeds[2].next_state, (std::vector<double>{2, 5}));
  EXPECT_FALSE(seeds[2].terminal);
  EXPECT_EQ(seeds[2].reward, -1);
  for (const auto& s : seeds) EXPECT_TRUE(s.history.empty());
}

TEST(MultiGoal, BadParametersAreRefused) {
  txenv_test::expect_refused("multi_goal", "{goal: g3}", "goal");
  txenv_test::expect_refused("multi_goal", "{start: [1, 1]}", "start");
  txenv_test::expect_refused("multi_goal", "{start: [4, 1]}", "start");
  txenv_test::expect_refused("multi_goal", "{seeds: all}", "seeds");
  txenv_test::expect_refused("multi_goal", "{delay: 2}", "delay");
}

}  // namespace
