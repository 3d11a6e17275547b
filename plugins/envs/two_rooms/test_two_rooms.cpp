// Two Room through the real ABI (texplore::Runtime), checked against
// docs/domains/two_rooms.md and the grid conventions of docs/domains.md.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"
TEXPLORE_ENV_CONFORMANCE(TwoRoomsConformance, "two_rooms", "{}");

namespace {

using txenv_test::Env;
using Cell = std::pair<int, int>;

constexpr uint32_t N = 0, S = 1, E = 2, W = 3;

Cell cell(const std::vector<double>& o) { return {static_cast<int>(o[0]), static_cast<int>(o[1])}; }

// Where a deterministic move from (r, c) ends.
Cell move_from(int r, int c, uint32_t a) {
  Env env("two_rooms", "{stochastic: false, start: [" + std::to_string(r) + ", " +
                           std::to_string(c) + "]}");
  env.reset(1);
  EXPECT_EQ(cell(env.obs), Cell(r, c));
  env.step(a);
  return cell(env.obs);
}

TEST(TwoRooms, SpecMatchesDomainsMd) {
  Env env("two_rooms");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "two_rooms");
  ASSERT_EQ(s.num_features(), 2u);
  EXPECT_EQ(s.features[0].name, "ROW");
  EXPECT_EQ(s.features[0].min, 0);
  EXPECT_EQ(s.features[0].max, 5);  // one above the reachable maximum, as reported by the code
  EXPECT_TRUE(s.features[0].is_integer);
  EXPECT_EQ(s.features[1].name, "COL");
  EXPECT_EQ(s.features[1].min, 0);
  EXPECT_EQ(s.features[1].max, 10);
  EXPECT_TRUE(s.features[1].is_integer);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"NORTH", "SOUTH", "EAST", "WEST"}));
  EXPECT_EQ(s.reward_min, -1);
  EXPECT_EQ(s.reward_max, 0);
  EXPECT_EQ(s.discount, 0.99);
  EXPECT_TRUE(s.episodic);
  EXPECT_EQ(s.max_steps, 1000u);
  EXPECT_EQ(s.action_rate_hz, 0);
  EXPECT_FALSE(s.has_realtime);
}

TEST(TwoRooms, WallsBlockAndTheDoorwayPasses) {
  // The wall column 5 blocks east-west moves except at the doorway (2, 5).
  for (int r : {0, 1, 3, 4}) {
    EXPECT_EQ(move_from(r, 4, E), Cell(r, 4)) << "row " << r;
    EXPECT_EQ(move_from(r, 6, W), Cell(r, 6)) << "row " << r;
  }
  EXPECT_EQ(move_from(2, 4, E), Cell(2, 5));
  EXPECT_EQ(move_from(2, 5, E), Cell(2, 6));
  EXPECT_EQ(move_from(2, 6, W), Cell(2, 5));
  EXPECT_EQ(move_from(2, 5, W), Cell(2, 4));
  // The doorway is a corridor: walls above and below it.
  EXPECT_EQ(move_from(2, 5, N), Cell(2, 5));
  EXPECT_EQ(move_from(2, 5, S), Cell(2, 5));
  // The outer boundary blocks (ROW 4 is the top row although ROW's bound is 5).
  EXPECT_EQ(move_from(4, 8, N), Cell(4, 8));
  EXPECT_EQ(move_from(0, 8, S), Cell(0, 8));
  EXPECT_EQ(move_from(3, 10, E), Cell(3, 10));
  EXPECT_EQ(move_from(3, 0, W), Cell(3, 0));
  // Ordinary moves follow ROW 0 = south.
  EXPECT_EQ(move_from(2, 8, N), Cell(3, 8));
  EXPECT_EQ(move_from(2, 8, S), Cell(1, 8));
  EXPECT_EQ(move_from(2, 8, E), Cell(2, 9));
  EXPECT_EQ(move_from(2, 8, W), Cell(2, 7));
}

TEST(TwoRooms, FloodFillReaches51Cells) {
  // Breadth-first search over deep copies of the env (deterministic mode):
  // every reachable cell is found by stepping copies.
  Env env("two_rooms", "{stochastic: false, max_steps: 0}");
  env.reset(3);
  std::set<Cell> seen{cell(env.obs)};
  std::vector<tx::Object> frontier;
  frontier.push_back(env.obj);
  std::vector<double> obs(2);
  while (!frontier.empty()) {
    std::vector<tx::Object> next;
    for (const tx::Object& o : frontier) {
      for (uint32_t a = 0; a < 4; ++a) {
        tx::Object copy = o;
        const tx::StepResult r = tx::EnvRef(copy).step(a, obs.data());
        if (seen.insert(cell(obs)).second && !r.terminated) next.push_back(std::move(copy));
      }
    }
    frontier = std::move(next);
  }
  EXPECT_EQ(seen.size(), 51u);
  for (const Cell& c : seen) {
    EXPECT_TRUE(c.second != 5 || c.first == 2) << "pocket (" << c.first << ", " << c.second << ")";
    EXPECT_GE(c.first, 0);
    EXPECT_LE(c.first, 4);
  }
  EXPECT_TRUE(seen.count({1, 1}));  // the goal
  EXPECT_TRUE(seen.count({2, 5}));  // the doorway
}

TEST(TwoRooms, SlipIsPointEightPointOnePointOne) {
  // From (2, 2) (no wall within one step) each action's outcome frequencies
  // over 20000 seeded steps: 0.8 intended, 0.1 each perpendicular.
  const std::map<uint32_t, std::vector<std::pair<Cell, double>>> expected = {
      {N, {{{3, 2}, 0.8}, {{2, 3}, 0.1}, {{2, 1}, 0.1}}},
      {S, {{{1, 2}, 0.8}, {{2, 3}, 0.1}, {{2, 1}, 0.1}}},
      {E, {{{2, 3}, 0.8}, {{3, 2}, 0.1}, {{1, 2}, 0.1}}},
      {W, {{{2, 1}, 0.8}, {{3, 2}, 0.1}, {{1, 2}, 0.1}}},
  };
  Env env("two_rooms", "{start: [2, 2]}");
  constexpr int kTrials = 20000;
  for (const auto& [a, outcomes] : expected) {
    std::map<Cell, int> counts;
    for (int i = 0; i < kTrials; ++i) {
      env.reset(1000003ull * a + static_cast<uint64_t>(i));
      const tx::StepResult r = env.step(a);
      EXPECT_EQ(r.reward, -1);
      ++counts[cell(env.obs)];
    }
    int total = 0;
    for (const auto& [c, p] : outcomes) {
      EXPECT_NEAR(counts[c] / double(kTrials), p, 0.01) << "action " << a;
      total += counts[c];
    }
    EXPECT_EQ(total, kTrials) << "an outcome outside the three expected ones";
  }
}

TEST(TwoRooms, GoalRewardAndTermination) {
  Env env("two_rooms", "{stochastic: false, start: [2, 1]}");
  env.reset(1);
  tx::StepResult r = env.step(E);  // (2,2): an ordinary step
  EXPECT_EQ(r.reward, -1);
  EXPECT_FALSE(r.terminated);
  r = env.step(W);
  r = env.step(S);  // into (1, 1)
  EXPECT_EQ(cell(env.obs), Cell(1, 1));
  EXPECT_EQ(r.reward, 0);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  try {
    env.step(N);
    ADD_FAILURE() << "stepping after the episode ended was accepted";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_STATE);
  }
  // A bump into a wall costs the normal step reward.
  Env bump("two_rooms", "{stochastic: false, start: [0, 6]}");
  bump.reset(1);
  r = bump.step(W);
  EXPECT_EQ(cell(bump.obs), Cell(0, 6));
  EXPECT_EQ(r.reward, -1);
}

TEST(TwoRooms, CapTruncatesWithoutTerminating) {
  Env env("two_rooms", "{stochastic: false, start: [0, 10]}");
  env.reset(1);
  for (int i = 1; i < 1000; ++i) {
    const tx::StepResult r = env.step(E);  // bumping the boundary forever
    ASSERT_FALSE(r.truncated) << "step " << i;
    ASSERT_FALSE(r.terminated);
  }
  const tx::StepResult r = env.step(E);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_THROW(env.step(E), tx::Error);
  env.reset(2);  // a reset starts a new episode
  EXPECT_FALSE(env.step(E).truncated);

  Env five("two_rooms", "{max_steps: 5, start: [0, 10], stochastic: false}");
  five.reset(1);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(five.step(N).truncated);
  EXPECT_TRUE(five.step(N).truncated);
  EXPECT_EQ(five.spec.max_steps, 5u);
}

TEST(TwoRooms, StartIsUniformOverTheRightRoom) {
  Env env("two_rooms");
  std::map<Cell, int> counts;
  constexpr int kResets = 25000;
  for (int i = 0; i < kResets; ++i) ++counts[cell(env.reset(static_cast<uint64_t>(i)))];
  EXPECT_EQ(counts.size(), 25u);
  for (const auto& [c, n] : counts) {
    EXPECT_GE(c.first, 0);
    EXPECT_LE(c.first, 4);
    EXPECT_GE(c.second, 6);
    EXPECT_LE(c.second, 10);
    EXPECT_NEAR(n / double(kResets), 1.0 / 25, 0.01);
  }
}

TEST(TwoRooms, ResetIsDeterministicForASeed) {
  Env a("two_rooms"), b("two_rooms");
  for (uint64_t seed : {0ull, 1ull, 42ull, 1ull << 40}) {
    EXPECT_EQ(a.reset(seed), b.reset(seed));
    for (int t = 0; t < 300; ++t) {
      const uint32_t act = static_cast<uint32_t>((t * 7 + 3) % 4);
      const tx::StepResult ra = a.step(act), rb = b.step(act);
      ASSERT_EQ(a.obs, b.obs);
      ASSERT_EQ(ra.reward, rb.reward);
      ASSERT_EQ(ra.terminated, rb.terminated);
      if (ra.terminated || ra.truncated) break;
    }
  }
}

TEST(TwoRooms, CopyContinuesIdentically) {
  Env env("two_rooms", "{max_steps: 0}");
  env.reset(11);
  for (int t = 0; t < 5; ++t) env.step(W);
  tx::Object copy = env.obj;
  tx::EnvRef c(copy);
  std::vector<double> obs(2);
  for (int t = 0; t < 500; ++t) {
    const uint32_t act = static_cast<uint32_t>(t % 3 == 0 ? N : (t % 3 == 1 ? W : S));
    const tx::StepResult r1 = env.step(act), r2 = c.step(act, obs.data());
    ASSERT_EQ(env.obs, obs) << "step " << t;
    ASSERT_EQ(r1.reward, r2.reward);
    ASSERT_EQ(r1.terminated, r2.terminated);
    if (r1.terminated) break;
  }
}

TEST(TwoRooms, SeedsNoneByDefaultCodeSeedsOnRequest) {
  EXPECT_TRUE(Env("two_rooms").seeds().empty());
  EXPECT_TRUE(Env("two_rooms", "{seeds: none}").seeds().empty());
  EXPECT_TRUE(Env("two_rooms", "{seeds: book}").seeds().empty());
  const auto seeds = Env("two_rooms", "{seeds: code}").seeds();
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[0].state, (std::vector<double>{2, 1}));
  EXPECT_EQ(seeds[0].action, S);
  EXPECT_EQ(seeds[0].next_state, (std::vector<double>{1, 1}));
  EXPECT_EQ(seeds[0].reward, 0);
  EXPECT_TRUE(seeds[0].terminal);
  EXPECT_TRUE(seeds[0].history.empty());
  EXPECT_EQ(seeds[1].state, (std::vector<double>{2, 6}));
  EXPECT_EQ(seeds[1].action, W);
  EXPECT_EQ(seeds[1].next_state, (std::vector<double>{2, 5}));
  EXPECT_EQ(seeds[1].reward, -1);
  EXPECT_FALSE(seeds[1].terminal);
}

// The book's grid drawn as a layout (column 5 as wall cells but the doorway)
// is the same world: from one start and seed, the same observations,
// rewards and episode ends under the same random actions.
const char* kBookGridDrawn =
    "layout: ['.....#.....', '.....#.....', '...........', '.G...#.....', '.....#.....']";

TEST(TwoRooms, TheBooksGridDrawnAsALayoutIsTheSameWorld) {
  Env book("two_rooms", "{start: [2, 8]}");
  Env drawn("two_rooms", std::string("{start: [2, 8], ") + kBookGridDrawn + "}");
  EXPECT_EQ(drawn.spec.features[0].max, 4);  // drawn grids report their own bounds
  EXPECT_EQ(drawn.spec.features[1].max, 10);
  EXPECT_GT(txenv_test::expect_same_world(book, drawn, 9, 3000), 0);
}

// A grid of one's own: walls, goal and start cells where drawn, the start
// uniform over the 'S' cells, the goal seed entering the goal.
TEST(TwoRooms, ADrawnLayoutHasItsWallsGoalAndStarts) {
  Env env("two_rooms", "{stochastic: false, seeds: code, layout: ['G.#', '..#', 'S.S']}");
  EXPECT_EQ(env.spec.features[0].max, 2);
  EXPECT_EQ(env.spec.features[1].max, 2);
  std::set<std::pair<int, int>> starts;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    env.reset(seed);
    starts.insert({static_cast<int>(env.obs[0]), static_cast<int>(env.obs[1])});
  }
  EXPECT_EQ(starts, (std::set<std::pair<int, int>>{{0, 0}, {0, 2}}));
  for (uint64_t seed = 0; env.reset(seed), env.obs[1] != 2; ++seed) {
  }  // a start at (0, 2)
  EXPECT_FALSE(env.step(2).terminated);               // EAST: the grid's edge
  EXPECT_EQ(env.obs, (std::vector<double>{0, 2}));
  env.step(0);                                        // NORTH: into (1, 2), a wall cell
  EXPECT_EQ(env.obs, (std::vector<double>{0, 2}));
  env.step(3);                                        // WEST to (0, 1)
  env.step(0);                                        // NORTH to (1, 1)
  env.step(0);                                        // NORTH to (2, 1)
  const tx::StepResult r = env.step(3);               // WEST into the goal (2, 0)
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 0);
  const auto seeds = env.seeds();
  ASSERT_EQ(seeds.size(), 1u) << "a drawn grid has no doorway seed";
  EXPECT_EQ(seeds[0].next_state, (std::vector<double>{2, 0}));
  EXPECT_TRUE(seeds[0].terminal);
}

TEST(TwoRooms, BadLayoutsAreRefused) {
  txenv_test::expect_refused("two_rooms", "{layout: ['G..', '..']}", "row 1 has 2 cells");
  txenv_test::expect_refused("two_rooms", "{layout: ['G.x']}", "unknown cell 'x'");
  txenv_test::expect_refused("two_rooms", "{layout: ['...']}", "exactly one goal");
  txenv_test::expect_refused("two_rooms", "{layout: ['G.G']}", "exactly one goal");
  txenv_test::expect_refused("two_rooms", "{layout: ['G.g']}", "multi_goal only");
  txenv_test::expect_refused("two_rooms", "{layout: ['G##']}", "no floor cell");
  txenv_test::expect_refused("two_rooms", "{layout: ['G.#'], start: [0, 2]}", "not a walkable cell");
  txenv_test::expect_refused("multi_goal", "{layout: ['G..']}", "second goal");
}

TEST(TwoRooms, BadParametersAreRefused) {
  txenv_test::expect_refused("two_rooms", "{seeds: all}", "seeds");
  txenv_test::expect_refused("two_rooms", "{stochastic: maybe}", "stochastic");
  txenv_test::expect_refused("two_rooms", "{max_steps: -1}", "max_steps");
  txenv_test::expect_refused("two_rooms", "{start: [0, 5]}", "start");  // a sealed pocket
  txenv_test::expect_refused("two_rooms", "{start: [5, 0]}", "start");  // outside the grid
  txenv_test::expect_refused("two_rooms", "{start: [1, 1]}", "start");  // the goal
  txenv_test::expect_refused("two_rooms", "{start: [1]}", "start");
  txenv_test::expect_refused("two_rooms", "{delay: 2}", "delay");  // not a two_rooms parameter
}

TEST(TwoRooms, ActionOutOfRangeIsRefused) {
  Env env("two_rooms");
  env.reset(1);
  try {
    env.step(4);
    ADD_FAILURE() << "action 4 accepted";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_INVALID_ARGUMENT);
  }
}

}  // namespace
