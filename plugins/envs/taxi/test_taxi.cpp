// Taxi facts from docs/domains/taxi.md (book Table B.8).
#include <deque>
#include <set>
#include <tuple>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {

// Book order: actions EAST, WEST, NORTH, SOUTH, PICK-UP, DROP-OFF; obs X, Y, P, D.
constexpr uint32_t E = 0, W = 1, N = 2, S = 3, PICK = 4, DROP = 5;
const int kLand[4][2] = {{4, 0}, {0, 3}, {4, 4}, {0, 0}};  // (ROW, COL) of R, B, G, Y

// The test's own copy of Dietterich's map: true when moving from (r, c) in
// direction a (book action index) is blocked.
bool blocked(int r, int c, uint32_t a) {
  const int nr = r + (a == N) - (a == S), nc = c + (a == E) - (a == W);
  if (nr < 0 || nr > 4 || nc < 0 || nc > 4) return true;
  const int left = std::min(c, nc);
  if (a == E || a == W) {
    if ((r == 0 || r == 1) && (left == 0 || left == 2)) return true;
    if ((r == 3 || r == 4) && left == 1) return true;
  }
  return false;
}

// First action of a shortest path from (r, c) to (tr, tc) on the map.
uint32_t toward(int r, int c, int tr, int tc) {
  int dist[5][5];
  for (auto& row : dist)
    for (int& d : row) d = -1;
  std::deque<std::pair<int, int>> q{{tr, tc}};
  dist[tr][tc] = 0;
  while (!q.empty()) {
    auto [qr, qc] = q.front();
    q.pop_front();
    for (uint32_t a = 0; a < 4; ++a) {
      const int nr = qr + (a == N) - (a == S), nc = qc + (a == E) - (a == W);
      if (nr < 0 || nr > 4 || nc < 0 || nc > 4 || dist[nr][nc] >= 0) continue;
      // Walls are symmetric: moving back from (nr, nc) must be open.
      const uint32_t back = a == N ? S : a == S ? N : a == E ? W : E;
      if (blocked(nr, nc, back)) continue;
      dist[nr][nc] = dist[qr][qc] + 1;
      q.push_back({nr, nc});
    }
  }
  for (uint32_t a = 0; a < 4; ++a) {
    if (blocked(r, c, a)) continue;
    const int nr = r + (a == N) - (a == S), nc = c + (a == E) - (a == W);
    if (dist[nr][nc] == dist[r][c] - 1) return a;
  }
  return E;
}

int row(const Env& e) { return static_cast<int>(e.obs[1]); }
int col(const Env& e) { return static_cast<int>(e.obs[0]); }
int pass(const Env& e) { return static_cast<int>(e.obs[2]); }
int dest(const Env& e) { return static_cast<int>(e.obs[3]); }

// Drives to landmark i; returns false if the episode ended on the way.
bool drive_to(Env& e, int i) {
  for (int k = 0; k < 200 && (row(e) != kLand[i][0] || col(e) != kLand[i][1]); ++k) {
    const tx::StepResult r = e.step(toward(row(e), col(e), kLand[i][0], kLand[i][1]));
    EXPECT_EQ(r.reward, -1);
    if (r.terminated || r.truncated) return false;
  }
  return row(e) == kLand[i][0] && col(e) == kLand[i][1];
}

}  // namespace

TEST(Taxi, SpecBookOrder) {
  Env e("taxi");
  ASSERT_EQ(e.spec.num_features(), 4u);
  const char* names[4] = {"X", "Y", "PASSENGER", "DESTINATION"};
  const double maxes[4] = {4, 4, 4, 3};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(e.spec.features[i].name, names[i]);
    EXPECT_EQ(e.spec.features[i].min, 0);
    EXPECT_EQ(e.spec.features[i].max, maxes[i]);
    EXPECT_TRUE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"EAST", "WEST", "NORTH", "SOUTH", "PICK-UP",
                                                       "DROP-OFF"}));
  EXPECT_EQ(e.spec.reward_min, -10);
  EXPECT_EQ(e.spec.reward_max, 20);
  EXPECT_DOUBLE_EQ(e.spec.discount, 0.99);
  EXPECT_TRUE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_TRUE(e.seeds().empty());  // Section 6.1.2: no seeds
}

TEST(Taxi, SpecCodeOrder) {
  Env e("taxi", "{ordering: code}");
  EXPECT_EQ(e.spec.features[0].name, "ROW");
  EXPECT_EQ(e.spec.features[1].name, "COL");
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"NORTH", "SOUTH", "EAST", "WEST", "PICK-UP",
                                                       "DROP-OFF"}));
  // Same world: equal seeds give the same start, with ROW/COL swapped.
  Env b("taxi");
  e.reset(5);
  b.reset(5);
  EXPECT_EQ(e.obs[0], b.obs[1]);
  EXPECT_EQ(e.obs[1], b.obs[0]);
  EXPECT_EQ(e.obs[2], b.obs[2]);
  EXPECT_EQ(e.obs[3], b.obs[3]);
  e.step(0);  // code NORTH
  b.step(N);
  EXPECT_EQ(e.obs[0], b.obs[1]);
}

TEST(Taxi, StartDistribution) {
  Env e("taxi");
  std::set<std::pair<int, int>> cells;
  int passenger_counts[5] = {0, 0, 0, 0, 0};
  for (uint64_t s = 0; s < 4000; ++s) {
    e.reset(s);
    cells.insert({row(e), col(e)});
    ++passenger_counts[pass(e)];
    ASSERT_NE(pass(e), dest(e));
    ASSERT_LE(pass(e), 3);
  }
  EXPECT_EQ(cells.size(), 25u);
  EXPECT_EQ(passenger_counts[4], 0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(passenger_counts[i] / 4000.0, 0.25, 0.03);
}

TEST(Taxi, WallsOfDietterichsMap) {
  // Deterministic random walk; every move checked against the map, and
  // every (cell, direction) pair is exercised.
  Env e("taxi", "{max_steps: 0}");
  tx::Rng pick(3);
  std::set<std::tuple<int, int, uint32_t>> tried;
  e.reset(1);
  for (int i = 0; i < 30000; ++i) {
    const uint32_t a = pick.index(4);
    const int r = row(e), c = col(e);
    const tx::StepResult res = e.step(a);
    ASSERT_EQ(res.reward, -1) << "navigation always costs -1, blocked or not";
    const int er = blocked(r, c, a) ? r : r + (a == N) - (a == S);
    const int ec = blocked(r, c, a) ? c : c + (a == E) - (a == W);
    ASSERT_EQ(row(e), er) << "from (" << r << "," << c << ") action " << a;
    ASSERT_EQ(col(e), ec) << "from (" << r << "," << c << ") action " << a;
    tried.insert({r, c, a});
  }
  EXPECT_EQ(tried.size(), 100u);
  // The named walls, explicitly.
  EXPECT_TRUE(blocked(0, 0, E) && blocked(1, 0, E) && blocked(0, 2, E) && blocked(1, 2, E));
  EXPECT_TRUE(blocked(3, 1, E) && blocked(4, 1, E) && blocked(4, 2, W));
  EXPECT_FALSE(blocked(2, 0, E) || blocked(2, 2, E) || blocked(3, 2, E) || blocked(0, 1, E));
}

TEST(Taxi, WrongPickUpAndDropOffCostTen) {
  Env e("taxi");
  int checked = 0;
  for (uint64_t s = 0; s < 50; ++s) {
    e.reset(s);
    const std::vector<double> before = e.obs;
    // DROP-OFF with nobody in the taxi.
    tx::StepResult r = e.step(DROP);
    EXPECT_EQ(r.reward, -10);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(e.obs, before);
    const int p = pass(e);
    if (row(e) != kLand[p][0] || col(e) != kLand[p][1]) {
      r = e.step(PICK);  // nobody waiting here
      EXPECT_EQ(r.reward, -10);
      EXPECT_EQ(e.obs, before);
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(Taxi, FullDeliveryPaysTwenty) {
  Env e("taxi");
  for (uint64_t s = 0; s < 30; ++s) {
    e.reset(s);
    const int p = pass(e), d = dest(e);
    ASSERT_TRUE(drive_to(e, p));
    tx::StepResult r = e.step(PICK);
    EXPECT_EQ(r.reward, -1);
    EXPECT_EQ(pass(e), 4);
    r = e.step(PICK);  // already in the taxi
    EXPECT_EQ(r.reward, -10);
    ASSERT_TRUE(drive_to(e, d));
    EXPECT_EQ(dest(e), d);  // deterministic: never fickle
    if (d != p) {
      // Dropping off at the destination is the only success.
      r = e.step(DROP);
      EXPECT_EQ(r.reward, 20);
      EXPECT_TRUE(r.terminated);
      EXPECT_EQ(pass(e), d);
    }
  }
}

TEST(Taxi, DropOffElsewhereCostsTen) {
  Env e("taxi");
  e.reset(7);
  const int p = pass(e), d = dest(e);
  ASSERT_TRUE(drive_to(e, p));
  e.step(PICK);
  int other = 0;
  while (other == d) ++other;
  ASSERT_TRUE(drive_to(e, other));
  const tx::StepResult r = e.step(DROP);
  EXPECT_EQ(r.reward, -10);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(pass(e), 4);
}

TEST(Taxi, StochasticSlipFrequencies) {
  Env e("taxi", "{stochastic: true, max_steps: 300}");
  // Cells where all four moves are open: every outcome is visible.
  auto open = [](int r, int c) {
    for (uint32_t a = 0; a < 4; ++a)
      if (blocked(r, c, a)) return false;
    return true;
  };
  // Observation order is X (=COL), Y (=ROW): feature 1 is the row.
  const auto st = txenv_test::move_stats(e, 1, 0, {{E, {0, 1}}, {W, {0, -1}}, {N, {1, 0}}, {S, {-1, 0}}},
                                         200000, open, 31);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.1, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.1, 0.01);
}

TEST(Taxi, FicklePassengerInStochasticMode) {
  Env e("taxi", "{stochastic: true, max_steps: 0}");
  int trials = 0, changed = 0;
  for (uint64_t s = 0; trials < 3000; ++s) {
    e.reset(s);
    const int p = pass(e);
    bool ok = true;
    for (int k = 0; k < 500 && (row(e) != kLand[p][0] || col(e) != kLand[p][1]); ++k)
      e.step(toward(row(e), col(e), kLand[p][0], kLand[p][1]));
    ok = row(e) == kLand[p][0] && col(e) == kLand[p][1];
    if (!ok) continue;
    e.step(PICK);
    const int d0 = dest(e);
    // Step until the taxi actually moves; the destination may change only then.
    for (int k = 0; k < 100; ++k) {
      const int r0 = row(e), c0 = col(e);
      e.step(toward(row(e), col(e), 2, 2 == r0 && 2 == c0 ? 3 : 2));
      if (row(e) != r0 || col(e) != c0) break;
      ASSERT_EQ(dest(e), d0) << "changed without a successful move";
    }
    ++trials;
    if (dest(e) != d0) ++changed;
    // Only that first move counts.
    const int d1 = dest(e);
    for (int k = 0; k < 20; ++k) e.step(toward(row(e), col(e), 2, 2));
    ASSERT_EQ(dest(e), d1);
  }
  EXPECT_NEAR(static_cast<double>(changed) / trials, 0.3, 0.03);
}

TEST(Taxi, LandmarkSeeds) {
  Env e("taxi", "{seeds: landmarks}");
  const auto seeds = e.seeds();
  ASSERT_EQ(seeds.size(), 8u);
  int drops = 0, picks = 0;
  for (const auto& s : seeds) {
    const int r = static_cast<int>(s.state[1]), c = static_cast<int>(s.state[0]);
    int landmark = -1;
    for (int i = 0; i < 4; ++i)
      if (kLand[i][0] == r && kLand[i][1] == c) landmark = i;
    ASSERT_GE(landmark, 0);
    if (s.action == DROP) {
      ++drops;
      EXPECT_EQ(s.state[2], 4);
      EXPECT_EQ(s.state[3], landmark);
      EXPECT_EQ(s.reward, 20);
      EXPECT_TRUE(s.terminal);
      EXPECT_EQ(s.next_state[2], landmark);
    } else {
      ASSERT_EQ(s.action, PICK);
      ++picks;
      EXPECT_EQ(s.state[2], landmark);
      EXPECT_NE(s.state[3], landmark);
      EXPECT_EQ(s.reward, -1);
      EXPECT_FALSE(s.terminal);
      EXPECT_EQ(s.next_state[2], 4);
    }
  }
  EXPECT_EQ(drops, 4);
  EXPECT_EQ(picks, 4);
  // Reproducible.
  const auto again = e.seeds();
  for (size_t i = 0; i < seeds.size(); ++i) EXPECT_EQ(seeds[i].state, again[i].state);
}

TEST(Taxi, DietterichsMapDrawnAsALayoutIsTheSameWorld) {
  const std::string drawn_map =
      "layout: ['R: | : :G', ' : | : : ', ' : : : : ', ' | : | : ', 'Y| : |B: ']";
  Env book("taxi", "{stochastic: true, seeds: landmarks}", 4),
      drawn("taxi", "{stochastic: true, seeds: landmarks, " + drawn_map + "}", 4);
  txenv_test::expect_same_spec(book, drawn);
  EXPECT_GT(txenv_test::expect_same_world(book, drawn, 2, 20000), 0);
  const auto a = book.seeds(), b = drawn.seeds();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].state, b[i].state);
}

// A 3 x 3 map with three landmarks, a '|' wall and a '-' wall: the spec,
// the landmarks' indices (B first as in the code, then A, C), the walls.
TEST(Taxi, ADrawnMapSetsWallsAndLandmarks) {
  const std::string map = "{seeds: landmarks, layout: ['A: :B', '-    ', ' | : ', 'C: : ']}";
  Env e("taxi", map);
  EXPECT_EQ(e.spec.features[0].max, 2);
  EXPECT_EQ(e.spec.features[1].max, 2);
  EXPECT_EQ(e.spec.features[2].max, 3);  // PASSENGER 3 = in the taxi
  EXPECT_EQ(e.spec.features[3].max, 2);
  const auto seeds = e.seeds();
  ASSERT_EQ(seeds.size(), 6u);
  const std::vector<std::vector<double>> drop_states = {{2, 2, 3, 0}, {0, 2, 3, 1}, {0, 0, 3, 2}};
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(seeds[2 * i].state, drop_states[i]) << "landmark " << i;
  std::set<int> passengers;
  bool at_wall_corner = false;
  for (uint64_t s = 0; s < 300; ++s) {
    e.reset(s);
    passengers.insert(int(e.obs[2]));
    ASSERT_NE(e.obs[2], e.obs[3]);
    if (e.obs[0] != 0 || e.obs[1] != 1 || at_wall_corner) continue;
    at_wall_corner = true;  // (X 0, Y 1): walled north ('-') and east ('|')
    e.step(N);
    e.step(E);
    EXPECT_EQ(e.obs[0], 0);
    EXPECT_EQ(e.obs[1], 1);
    e.step(S);
    EXPECT_EQ(e.obs[1], 0);
    e.step(E);
    e.step(N);
    e.step(N);
    EXPECT_EQ(e.obs[0], 1);
    EXPECT_EQ(e.obs[1], 2);
    e.step(W);  // (X 0, Y 2) is A: entered from the east, not from the south
    EXPECT_EQ(e.obs[0], 0);
    e.step(S);
    EXPECT_EQ(e.obs[1], 2) << "the '-' wall blocks the way south";
  }
  EXPECT_TRUE(at_wall_corner);
  EXPECT_EQ(passengers, (std::set<int>{0, 1, 2}));
}

TEST(Taxi, RefusesBadLayouts) {
  txenv_test::expect_refused("taxi", "{layout: ['R: : ']}", "at least two landmarks");
  txenv_test::expect_refused("taxi", "{layout: ['R: :R']}", "drawn twice");
  txenv_test::expect_refused("taxi", "{layout: ['R: :G', 'Y: ']}", "cell row 1 has 3 characters");
  txenv_test::expect_refused("taxi", "{layout: ['R:x:G']}", "unknown cell 'x'");
  txenv_test::expect_refused("taxi", "{layout: ['R/ :G']}", "unknown separator '/'");
  txenv_test::expect_refused("taxi", "{layout: ['- - -', 'R: :G']}", "does not lie between two cell rows");
  txenv_test::expect_refused("taxi", "{layout: ['R: :G', '- - -']}", "does not lie between two cell rows");
  txenv_test::expect_refused("taxi", "{layout: ['R::G']}", "2n - 1");
}

TEST(Taxi, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("taxi", "{stochastic: true}", 9, 500);
  Env e("taxi", "{stochastic: true}");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
}

TEST(Taxi, RefusesBadParameters) {
  txenv_test::expect_refused("taxi", "{ordering: alphabetical}", "ordering");
  txenv_test::expect_refused("taxi", "{seeds: all}", "seeds");
  txenv_test::expect_refused("taxi", "{max_steps: -3}", "max_steps");
  Env e("taxi");
  EXPECT_THROW(e.step(6), tx::Error);
}

TEXPLORE_ENV_CONFORMANCE(TaxiConformance, "taxi", "{}");
TEXPLORE_ENV_CONFORMANCE(TaxiStochasticConformance, "taxi", "{stochastic: true, ordering: code}");
