// Four Rooms facts from docs/domains/four_rooms.md.
#include <set>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {

constexpr uint32_t N = 0, S = 1, E = 2, W = 3;

// The test's own copy of the map: rooms and the four doorways.
bool open(int r, int c) {
  if (r < 0 || r > 10 || c < 0 || c > 10) return false;
  if (r <= 4 && c <= 4) return true;              // lower-left
  if (r >= 6 && c <= 4) return true;              // upper-left
  if (r <= 3 && c >= 6) return true;              // lower-right
  if (r >= 5 && c >= 6) return true;              // upper-right
  return (r == 1 && c == 5) || (r == 8 && c == 5) || (r == 5 && c == 1) || (r == 4 && c == 8);
}

// The code's map drawn as a layout is the same world: the same path from
// the upper-left room's corner meets the same walls and doorways and ends in
// the goal at the same step.
TEST(FourRooms, TheCodesMapDrawnAsALayoutIsTheSameWorld) {
  const std::string drawn_map =
      "{stochastic: false, layout: ['S....#.....', '.....#.....', '...........', '.....#.....', "
      "'.....#.....', '#.####.....', '.....###.##', '.....#.....', '.....#.....', '..........G', "
      "'.....#.....']}";
  txenv_test::Env book("four_rooms", "{stochastic: false}"), drawn("four_rooms", drawn_map);
  for (uint64_t seed = 0; book.reset(seed), !(book.obs[0] == 10 && book.obs[1] == 0); ++seed) {
  }
  drawn.reset(1);
  ASSERT_EQ(drawn.obs, (std::vector<double>{10, 0}));
  const uint32_t N = 0, S = 1, E = 2;
  (void)N;
  const std::vector<uint32_t> path = {S, S, S, S, S, E, S, S, S, S, S, E, E, E, E, E, E, E, E, E};
  for (size_t i = 0; i < path.size(); ++i) {
    const tx::StepResult rb = book.step(path[i]), rd = drawn.step(path[i]);
    ASSERT_EQ(book.obs, drawn.obs) << "step " << i;
    ASSERT_EQ(rb.terminated, rd.terminated) << "step " << i;
    if (i + 1 < path.size()) ASSERT_FALSE(rb.terminated) << "step " << i;
    else EXPECT_TRUE(rb.terminated) << "the path ends in the goal";
  }
  EXPECT_EQ(book.obs, (std::vector<double>{1, 10}));
  txenv_test::expect_refused("four_rooms", "{layout: ['S..']}", "exactly one goal");
  txenv_test::expect_refused("four_rooms", "{layout: ['SGx']}", "unknown cell 'x'");
  txenv_test::expect_refused("four_rooms", "{layout: ['G#', '#']}", "row 1 has 1 cells");
}

}  // namespace

TEST(FourRooms, Spec) {
  Env e("four_rooms");
  ASSERT_EQ(e.spec.num_features(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(e.spec.features[i].min, 0);
    EXPECT_EQ(e.spec.features[i].max, 10);
    EXPECT_TRUE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.features[0].name, "ROW");
  EXPECT_EQ(e.spec.features[1].name, "COL");
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"NORTH", "SOUTH", "EAST", "WEST"}));
  EXPECT_EQ(e.spec.reward_min, -1);
  EXPECT_EQ(e.spec.reward_max, 0);
  EXPECT_TRUE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_TRUE(e.seeds().empty());
}

TEST(FourRooms, StartInUpperLeftRoom) {
  Env e("four_rooms");
  std::set<std::pair<int, int>> starts;
  for (uint64_t s = 0; s < 3000; ++s) {
    e.reset(s);
    ASSERT_GE(e.obs[0], 6);
    ASSERT_LE(e.obs[1], 4);
    starts.insert({int(e.obs[0]), int(e.obs[1])});
  }
  EXPECT_EQ(starts.size(), 25u);
}

TEST(FourRooms, MapWallsAndReachableCells) {
  Env e("four_rooms", "{stochastic: false, max_steps: 0}");
  tx::Rng pick(8);
  std::set<std::pair<int, int>> seen;
  int goals = 0;
  e.reset(1);
  for (int i = 0; i < 200000; ++i) {
    const int r = int(e.obs[0]), c = int(e.obs[1]);
    seen.insert({r, c});
    const uint32_t a = pick.index(4);
    const int nr = r + (a == N) - (a == S), nc = c + (a == E) - (a == W);
    const tx::StepResult res = e.step(a);
    const bool moves = open(nr, nc);
    ASSERT_EQ(int(e.obs[0]), moves ? nr : r) << "from (" << r << "," << c << ") a=" << a;
    ASSERT_EQ(int(e.obs[1]), moves ? nc : c) << "from (" << r << "," << c << ") a=" << a;
    const bool goal = e.obs[0] == 1 && e.obs[1] == 10;
    ASSERT_EQ(res.reward, goal ? 0.0 : -1.0);
    ASSERT_EQ(res.terminated, goal);
    if (goal) {
      seen.insert({1, 10});
      ++goals;
      e.reset(1000 + i);
    }
  }
  EXPECT_EQ(seen.size(), 104u);  // flood fill: 104 reachable cells
  EXPECT_GT(goals, 0);
}

TEST(FourRooms, DoorwaysAreCorridors) {
  // Walk from the upper-left room through (8,5) to the upper-right room.
  Env e("four_rooms", "{stochastic: false}");
  e.reset(2);
  while (e.obs[0] < 8) e.step(N);
  while (e.obs[0] > 8) e.step(S);
  while (e.obs[1] < 5) e.step(E);
  EXPECT_EQ(e.obs, (std::vector<double>{8, 5}));
  e.step(N);
  EXPECT_EQ(e.obs, (std::vector<double>{8, 5}));
  e.step(S);
  EXPECT_EQ(e.obs, (std::vector<double>{8, 5}));
  e.step(E);
  EXPECT_EQ(e.obs, (std::vector<double>{8, 6}));
}

TEST(FourRooms, SlipFrequencies) {
  Env e("four_rooms", "{max_steps: 300}");
  auto inner = [](int r, int c) {
    return open(r + 1, c) && open(r - 1, c) && open(r, c + 1) && open(r, c - 1) &&
           !(r == 1 && c == 10);
  };
  const auto st = txenv_test::move_stats(e, 0, 1, {{N, {1, 0}}, {S, {-1, 0}}, {E, {0, 1}}, {W, {0, -1}}},
                                         50000, inner, 41);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.1, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.1, 0.01);
}

TEST(FourRooms, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("four_rooms", "{}", 9, 500);
  Env e("four_rooms");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
  txenv_test::expect_refused("four_rooms", "{stochastic: 0.5}", "stochastic");
  txenv_test::expect_refused("four_rooms", "{goal: [1, 10]}", "goal");
}

TEXPLORE_ENV_CONFORMANCE(FourRoomsConformance, "four_rooms", "{}");
