// Arbitrary Goal facts from docs/domains/arbitrary_goal.md (book Table B.12).
#include <map>
#include <set>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {
constexpr uint32_t E = 0, W = 1, N = 2, S = 3;

// Sweeps the deterministic grid until the goal is entered; returns its cell.
std::pair<int, int> find_goal(Env& e) {
  auto at = [&] { return std::make_pair(int(e.obs[0]), int(e.obs[1])); };
  for (int i = 0; i < 10; ++i) {
    if (e.step(W).terminated) return at();
    if (e.step(S).terminated) return at();
  }
  for (int row = 0; row < 11; ++row) {
    for (int k = 0; k < 10; ++k)
      if (e.step(row % 2 == 0 ? E : W).terminated) return at();
    if (e.step(N).terminated) return at();
  }
  ADD_FAILURE() << "goal not found";
  return {-1, -1};
}
}  // namespace

TEST(ArbitraryGoal, Spec) {
  Env e("arbitrary_goal");
  ASSERT_EQ(e.spec.num_features(), 3u);
  EXPECT_EQ(e.spec.features[0].name, "X");
  EXPECT_EQ(e.spec.features[1].name, "Y");
  EXPECT_EQ(e.spec.features[2].name, "GOAL-ID");
  EXPECT_EQ(e.spec.features[0].max, 10);
  EXPECT_EQ(e.spec.features[1].max, 10);
  EXPECT_EQ(e.spec.features[2].max, 120);
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"EAST", "WEST", "NORTH", "SOUTH"}));
  EXPECT_EQ(e.spec.reward_min, -1);
  EXPECT_EQ(e.spec.reward_max, 2);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_TRUE(e.seeds().empty());
}

TEST(ArbitraryGoal, FixedOneToOneIdToGoalMap) {
  Env e("arbitrary_goal", "{stochastic: false}", 77);
  std::map<int, std::pair<int, int>> goal_of;
  std::set<int> ids;
  for (uint64_t s = 0; s < 600; ++s) {
    e.reset(s);
    const int id = int(e.obs[2]);
    ids.insert(id);
    const auto g = find_goal(e);
    const auto it = goal_of.find(id);
    if (it != goal_of.end()) {
      EXPECT_EQ(it->second, g) << "id " << id << " moved its goal";
    } else {
      goal_of[id] = g;
    }
    EXPECT_EQ(e.obs[2], id);  // the id never changes within an episode
  }
  EXPECT_GT(ids.size(), 110u);  // ids uniform over 0..120
  std::set<std::pair<int, int>> cells;
  for (const auto& kv : goal_of) cells.insert(kv.second);
  EXPECT_EQ(cells.size(), goal_of.size()) << "two ids share a goal cell";
}

TEST(ArbitraryGoal, MapIsNotTheIdentity) {
  Env e("arbitrary_goal", "{stochastic: false}", 5);
  int identity = 0;
  for (uint64_t s = 0; s < 100; ++s) {
    e.reset(s);
    const int id = int(e.obs[2]);
    const auto g = find_goal(e);
    if (g.second * 11 + g.first == id) ++identity;
  }
  EXPECT_LT(identity, 10);
}

TEST(ArbitraryGoal, MappingSeed) {
  // Same mapping_seed, different object seeds: same id -> same goal.
  Env a("arbitrary_goal", "{stochastic: false, mapping_seed: 9}", 1);
  Env b("arbitrary_goal", "{stochastic: false, mapping_seed: 9}", 2);
  for (uint64_t s = 0; s < 30; ++s) {
    a.reset(s);
    b.reset(s);
    ASSERT_EQ(a.obs, b.obs);
    EXPECT_EQ(find_goal(a), find_goal(b));
  }
  txenv_test::expect_refused("arbitrary_goal", "{mapping_seed: -5}", "mapping_seed");
  txenv_test::expect_refused("sensor_goal", "{mapping_seed: 3}", "mapping_seed");
}

TEST(ArbitraryGoal, RewardsAndSlips) {
  Env e("arbitrary_goal", "{max_steps: 400}");
  const auto st = txenv_test::move_stats(e, 1, 0, {{E, {0, 1}}, {W, {0, -1}}, {N, {1, 0}}, {S, {-1, 0}}},
                                         40000, [](int y, int x) { return y > 0 && y < 10 && x > 0 && x < 10; },
                                         52);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.1, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.1, 0.01);
  Env d("arbitrary_goal", "{stochastic: false}");
  d.reset(3);
  double total = 0;
  int steps = 0;
  tx::StepResult r;
  auto at = [&] { return std::make_pair(int(d.obs[0]), int(d.obs[1])); };
  (void)at;
  // Step until the goal: every step -1, the goal step +2.
  for (int i = 0; i < 10 && !r.terminated; ++i) { r = d.step(W); total += r.reward; ++steps; }
  for (int i = 0; i < 10 && !r.terminated; ++i) { r = d.step(S); total += r.reward; ++steps; }
  for (int row = 0; row < 11 && !r.terminated; ++row) {
    for (int k = 0; k < 10 && !r.terminated; ++k) { r = d.step(row % 2 == 0 ? E : W); total += r.reward; ++steps; }
    if (!r.terminated) { r = d.step(N); total += r.reward; ++steps; }
  }
  ASSERT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 2);
  EXPECT_EQ(total, 2 - (steps - 1));
}

TEST(ArbitraryGoal, AnOpenLayoutIsTheDefaultWorld) {
  std::string rows = "[";
  for (int r = 0; r < 11; ++r) rows += r ? ", '...........'" : "'...........'";
  Env book("arbitrary_goal", "{}", 3), drawn("arbitrary_goal", "{layout: " + rows + "]}", 3);
  txenv_test::expect_same_spec(book, drawn);
  EXPECT_GT(txenv_test::expect_same_world(book, drawn, 5, 4000), 0);
}

// GOAL-ID names the 'G' cells only: three ids, three distinct goals.
TEST(ArbitraryGoal, ALayoutsGoalCellsAreTheIds) {
  Env e("arbitrary_goal", "{stochastic: false, layout: ['G.G', '.#.', '..G']}", 8);
  ASSERT_EQ(e.spec.features[2].max, 2);
  std::map<int, std::pair<int, int>> goal_of;
  for (uint64_t s = 0; s < 60; ++s) {
    e.reset(s);
    ASSERT_FALSE(e.obs[0] == 1 && e.obs[1] == 1) << "started on the wall";
    // A sweep of the 3 x 3 ring: W, W, S, S, then E, E, N, N, W, W.
    std::pair<int, int> found{-1, -1};
    for (uint32_t a : {W, W, S, S, E, E, N, N, W, W}) {
      if (e.step(a).terminated) {
        found = {int(e.obs[0]), int(e.obs[1])};
        break;
      }
    }
    ASSERT_NE(found.first, -1) << "goal not reached";
    const auto it = goal_of.emplace(int(e.obs[2]), found).first;
    EXPECT_EQ(it->second, found);
  }
  ASSERT_EQ(goal_of.size(), 3u);
  std::set<std::pair<int, int>> cells;
  for (const auto& kv : goal_of) cells.insert(kv.second);
  EXPECT_EQ(cells, (std::set<std::pair<int, int>>{{0, 2}, {2, 2}, {2, 0}}));
  txenv_test::expect_refused("arbitrary_goal", "{layout: ['G.'], height: 4}", "disagrees with the layout's 1 rows");
}

TEST(ArbitraryGoal, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("arbitrary_goal", "{}", 9, 500, /*same_object_seed=*/true);
  txenv_test::expect_reset_deterministic("arbitrary_goal", "{mapping_seed: 4}", 9, 500);
  Env e("arbitrary_goal");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
}

TEXPLORE_ENV_CONFORMANCE(ArbitraryGoalConformance, "arbitrary_goal", "{}");
