// Light World facts from docs/domains/light_world.md (book Section 6.2.2, Table
// B.10; the episodic LEO variant of Section 6.3.2).
#include <cmath>
#include <map>
#include <set>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {

// Book order.
constexpr uint32_t E = 0, W = 1, N = 2, S = 3, PRESS = 4, PICKUP = 5;
enum F { ID = 0, X = 1, Y = 2, KEY = 3, LOCKED = 4, RED = 5, GREEN = 9, BLUE = 13 };
enum Side { SE = 0, SW = 1, SN = 2, SS = 3 };  // offsets within a colour block

// The test's own copy of the room table (docs/domains/light_world.md).
struct Room { int h, w, lock_y, lock_x, door_y, door_x; uint32_t exit; int entry_y, entry_x; };
const Room kRoom[4] = {{8, 7, 2, 6, 5, 6, E, 3, 0},
                       {6, 5, 0, 3, 0, 1, S, 7, 1},
                       {8, 5, 3, 4, 3, 0, W, 3, 6},
                       {6, 7, 0, 4, 5, 2, N, 0, 2}};

int ix(const Env& e, int f) { return static_cast<int>(e.obs[f]); }

// Book sensor value for a light d cells away in that direction.
double book(int d) { return 1.0 - d / 20.0; }

// Distance along one axis from a pair of opposite book sensors: +d when the
// light is in the positive direction, -d in the negative one.
int offset(double pos, double neg) {
  if (pos > 0) return static_cast<int>(std::lround((1.0 - pos) * 20));
  EXPECT_GT(neg, 0) << "light not seen on this axis";
  return -static_cast<int>(std::lround((1.0 - neg) * 20));
}

// Deterministic driving helpers (book order, stochastic: false).
struct Driver {
  Env& e;
  double total = 0;
  int steps = 0;
  bool ended = false;
  tx::StepResult go(uint32_t a) {
    const tx::StepResult r = e.step(a);
    total += r.reward;
    ++steps;
    ended = r.terminated || r.truncated;
    return r;
  }
  void inward() {
    const Room& r = kRoom[ix(e, ID)];
    const int y = ix(e, Y), x = ix(e, X);
    if (x == 0) go(E);
    else if (x == r.w - 1) go(W);
    else if (y == 0) go(N);
    else if (y == r.h - 1) go(S);
  }
  void to_interior(int ty, int tx) {
    inward();
    while (ix(e, Y) < ty) go(N);
    while (ix(e, Y) > ty) go(S);
    while (ix(e, X) < tx) go(E);
    while (ix(e, X) > tx) go(W);
    EXPECT_EQ(ix(e, Y), ty);
    EXPECT_EQ(ix(e, X), tx);
  }
  // Onto a lock/door cell of the boundary: via its inner neighbour.
  void to_wall(int ty, int tx) {
    const Room& r = kRoom[ix(e, ID)];
    int iy = ty, ixx = tx;
    uint32_t last = E;
    if (tx == r.w - 1) ixx = tx - 1, last = E;
    else if (tx == 0) ixx = 1, last = W;
    else if (ty == r.h - 1) iy = ty - 1, last = N;
    else iy = 1, last = S;
    to_interior(iy, ixx);
    go(last);
    EXPECT_EQ(ix(e, Y), ty);
    EXPECT_EQ(ix(e, X), tx);
  }
  // Solves the current room; returns the reward of the leaving step.
  double solve_room() {
    const int room = ix(e, ID);
    const Room& r = kRoom[room];
    if (room == 2) {
      EXPECT_EQ(e.obs[KEY], 1) << "room 2 has no key: entered holding one";
    } else {
      EXPECT_EQ(e.obs[KEY], 0);
      inward();
      const int ky = ix(e, Y) + offset(e.obs[RED + SN], e.obs[RED + SS]);
      const int kx = ix(e, X) + offset(e.obs[RED + SE], e.obs[RED + SW]);
      to_interior(ky, kx);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(e.obs[RED + k], 1.0) << "standing on the key";
      go(PICKUP);
      EXPECT_EQ(e.obs[KEY], 1);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(e.obs[RED + k], 0.0) << "key light off once held";
    }
    to_wall(r.lock_y, r.lock_x);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(e.obs[BLUE + k], 0.0) << "door light off while closed";
    EXPECT_EQ(e.obs[LOCKED], 1);
    go(PRESS);
    EXPECT_EQ(e.obs[LOCKED], 0);
    EXPECT_GT(e.obs[BLUE + SE] + e.obs[BLUE + SW] + e.obs[BLUE + SN] + e.obs[BLUE + SS], 0.0);
    to_wall(r.door_y, r.door_x);
    const tx::StepResult last = go(r.exit);
    const Room& next = kRoom[(room + 1) % 4];
    (void)next;
    EXPECT_EQ(ix(e, ID), (room + 1) % 4);
    EXPECT_EQ(ix(e, Y), r.entry_y);
    EXPECT_EQ(ix(e, X), r.entry_x);
    EXPECT_EQ(e.obs[LOCKED], 1);
    return last.reward;
  }
};

}  // namespace

TEST(LightWorld, SpecBookOrder) {
  Env e("light_world");
  const std::vector<std::string> names = {
      "ID", "X", "Y", "KEY", "LOCKED", "RED-E", "RED-W", "RED-N", "RED-S", "GREEN-E", "GREEN-W",
      "GREEN-N", "GREEN-S", "BLUE-E", "BLUE-W", "BLUE-N", "BLUE-S"};
  ASSERT_EQ(e.spec.num_features(), 17u);
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(e.spec.features[i].name, names[i]);
  EXPECT_EQ(e.spec.features[ID].max, 3);
  EXPECT_EQ(e.spec.features[X].max, 8);
  EXPECT_EQ(e.spec.features[Y].max, 8);
  EXPECT_EQ(e.spec.features[KEY].max, 1);
  EXPECT_EQ(e.spec.features[LOCKED].max, 1);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(e.spec.features[i].is_integer);
  for (int i = 5; i < 17; ++i) {
    EXPECT_EQ(e.spec.features[i].min, 0);
    EXPECT_EQ(e.spec.features[i].max, 1);
    EXPECT_FALSE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.actions,
            (std::vector<std::string>{"EAST", "WEST", "NORTH", "SOUTH", "PRESS", "PICKUP"}));
  EXPECT_EQ(e.spec.reward_min, 0);
  EXPECT_EQ(e.spec.reward_max, 10);
  EXPECT_FALSE(e.spec.episodic);  // continuing by default
  EXPECT_EQ(e.spec.max_steps, 0u);
  EXPECT_DOUBLE_EQ(e.spec.action_rate_hz, 2.5);
  EXPECT_TRUE(e.seeds().empty());
}

TEST(LightWorld, SpecCodeOrderAndSensors) {
  Env e("light_world", "{ordering: code, sensors: code}");
  const std::vector<std::string> names = {
      "Y", "X", "HAVE-KEY", "DOOR-OPEN", "ROOM-ID", "KEY-N", "KEY-E", "KEY-W", "KEY-S", "LOCK-N",
      "LOCK-E", "LOCK-W", "LOCK-S", "DOOR-N", "DOOR-E", "DOOR-W", "DOOR-S"};
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(e.spec.features[i].name, names[i]);
  for (int i = 5; i < 17; ++i) {
    EXPECT_EQ(e.spec.features[i].max, 10);
    EXPECT_TRUE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.actions,
            (std::vector<std::string>{"NORTH", "EAST", "WEST", "SOUTH", "PICKUP", "PRESS"}));
  // Code sensors: 10 - d to the lock at (2, 6) of room 0; door closed.
  for (uint64_t s = 0; s < 50; ++s) {
    e.reset(s);
    const int y = ix(e, 0), x = ix(e, 1);
    EXPECT_EQ(e.obs[3], 0);                         // DOOR-OPEN
    EXPECT_EQ(e.obs[10], 10 - (6 - x));             // LOCK-E
    EXPECT_EQ(e.obs[9], y <= 2 ? 10 - (2 - y) : 0); // LOCK-N
    EXPECT_EQ(e.obs[12], y >= 2 ? 10 - (y - 2) : 0);// LOCK-S
    EXPECT_EQ(e.obs[11], 0);                        // LOCK-W: the lock is east
    for (int k = 13; k < 17; ++k) EXPECT_EQ(e.obs[k], 0);
  }
}

TEST(LightWorld, StartState) {
  Env e("light_world");
  std::set<std::pair<int, int>> cells;
  for (uint64_t s = 0; s < 2000; ++s) {
    e.reset(s);
    EXPECT_EQ(e.obs[ID], 0);
    EXPECT_EQ(e.obs[KEY], 0);
    EXPECT_EQ(e.obs[LOCKED], 1);
    cells.insert({ix(e, Y), ix(e, X)});
  }
  EXPECT_EQ(cells.size(), 30u);  // uniform interior cell: y 1..6, x 1..5
  EXPECT_EQ(cells.begin()->first, 1);
  EXPECT_EQ(cells.rbegin()->first, 6);
}

TEST(LightWorld, BookSensorsFallLinearlyToZeroAtTwentySteps) {
  // Random deterministic walk in room 0 (never PRESS, so the door stays
  // shut and the room is never left); the lock light at (2, 6) is always on.
  Env e("light_world", "{stochastic: false}");
  tx::Rng pick(12);
  std::set<int> distances;
  e.reset(3);
  for (int i = 0; i < 5000; ++i) {
    e.step(pick.index(4));
    ASSERT_EQ(e.obs[ID], 0);
    const int y = ix(e, Y), x = ix(e, X);
    const int dx = 6 - x;
    ASSERT_GE(dx, 0);
    EXPECT_DOUBLE_EQ(e.obs[GREEN + SE], 1.0 - dx / 20.0);
    EXPECT_DOUBLE_EQ(e.obs[GREEN + SW], x == 6 ? 1.0 : 0.0);
    EXPECT_DOUBLE_EQ(e.obs[GREEN + SN], y <= 2 ? 1.0 - (2 - y) / 20.0 : 0.0);
    EXPECT_DOUBLE_EQ(e.obs[GREEN + SS], y >= 2 ? 1.0 - (y - 2) / 20.0 : 0.0);
    // Linear in d with value 1 at d = 0 and slope -1/20, i.e. 0 at d = 20.
    const double v = e.obs[GREEN + SE];
    EXPECT_NEAR(v + dx * 0.05, 1.0, 1e-12);
    distances.insert(dx);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(e.obs[BLUE + k], 0.0);
  }
  EXPECT_GE(distances.size(), 6u);  // d = 0 (on the lock) .. 5 all seen
  EXPECT_TRUE(distances.count(0));
  EXPECT_DOUBLE_EQ(book(0), 1.0);
  EXPECT_DOUBLE_EQ(book(20), 0.0);
}

TEST(LightWorld, WallsAndLockCell) {
  Env e("light_world", "{stochastic: false}");
  Driver d{e};
  e.reset(4);
  d.to_wall(2, 6);  // the lock
  d.go(N);          // along the wall: blocked
  EXPECT_EQ(ix(e, Y), 2);
  EXPECT_EQ(ix(e, X), 6);
  d.go(E);          // outward: blocked
  EXPECT_EQ(ix(e, X), 6);
  d.go(PRESS);      // without the key: nothing
  EXPECT_EQ(e.obs[LOCKED], 1);
  d.to_wall(5, 6);  // the closed door can be stood on
  const tx::StepResult r = d.go(E);  // but not passed
  EXPECT_EQ(r.reward, 0);
  EXPECT_EQ(ix(e, ID), 0);
  EXPECT_EQ(ix(e, X), 6);
  // Boundary cells other than lock/door cannot be entered.
  d.to_interior(1, 1);
  d.go(S);
  EXPECT_EQ(ix(e, Y), 1);
  d.go(W);
  EXPECT_EQ(ix(e, X), 1);
  EXPECT_EQ(d.total, 0);  // 0 per step in the continuing task
}

TEST(LightWorld, ContinuingCycleThroughAllRooms) {
  Env e("light_world", "{stochastic: false}");
  e.reset(21);
  Driver d{e};
  for (int lap = 0; lap < 8; ++lap) {
    const double leave = d.solve_room();
    EXPECT_EQ(leave, 10);
    EXPECT_FALSE(d.ended);
  }
  EXPECT_EQ(d.total, 80);  // +10 per room, 0 otherwise
  EXPECT_EQ(ix(e, ID), 0);
}

TEST(LightWorld, EpisodicLeoVariant) {
  Env e("light_world", "{stochastic: false, variant: episodic}");
  EXPECT_TRUE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 2000u);
  EXPECT_EQ(e.spec.reward_min, -1);
  EXPECT_EQ(e.spec.reward_max, 10);
  e.reset(5);
  Driver d{e};
  const double leave = d.solve_room();
  EXPECT_EQ(leave, 10);  // replaces the -1
  EXPECT_TRUE(d.ended);
  EXPECT_EQ(d.total, 10 - (d.steps - 1));
  EXPECT_THROW(e.step(E), tx::Error);
  Env capped("light_world", "{variant: episodic, max_steps: 3}");
  capped.reset(1);
  capped.step(PRESS);
  capped.step(PRESS);
  EXPECT_TRUE(capped.step(PRESS).truncated);
}

TEST(LightWorld, MoveNoise) {
  Env e("light_world");
  // Interior cells of room 0 whose four neighbours are interior too; no
  // PRESS/PICKUP among the actions, so the agent stays in room 0.
  const auto st = txenv_test::move_stats(
      e, Y, X, {{E, {0, 1}}, {W, {0, -1}}, {N, {1, 0}}, {S, {-1, 0}}}, 70000,
      [](int y, int x) { return y >= 2 && y <= 5 && x >= 2 && x <= 4; }, 17);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.9, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.05, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.05, 0.01);
}

TEST(LightWorld, PickupWorksWithProbabilityPointNine) {
  Env e("light_world");
  int tries = 0, worked = 0;
  for (uint64_t s = 0; tries < 3000; ++s) {
    e.reset(s);
    // Stand on the key: the stochastic moves are re-planned until there.
    for (int k = 0; k < 200; ++k) {
      const int dy = offset(e.obs[RED + SN], e.obs[RED + SS]);
      const int dx = offset(e.obs[RED + SE], e.obs[RED + SW]);
      if (dy == 0 && dx == 0) break;
      e.step(dy > 0 ? N : dy < 0 ? S : dx > 0 ? E : W);
    }
    if (e.obs[RED + SE] != 1.0 || e.obs[RED + SN] != 1.0) continue;
    e.step(PICKUP);
    ++tries;
    if (e.obs[KEY] == 1) ++worked;
  }
  EXPECT_NEAR(worked / 3000.0, 0.9, 0.02);
}

namespace {
// The code's four rooms drawn with `rooms` (north row first).
const std::string kBookRoomsDrawn =
    "rooms: ['#######', '#.....#', '#.....D', '#.....#', '#.....#', '#.....L', '#.....#', '##E####', '', "
    "'#####', '#...#', 'E...#', '#...#', '#...#', '#D#L#', '', "
    "'#E###', '#...#', '#...#', '#...#', 'D...L', '#...#', '#...#', '#####', '', "
    "'##D####', '#.....#', '#.....E', '#.....#', '#.....#', '####L##'], keyless_rooms: [2]";
}  // namespace

// Drawn, the code's rooms are the same world: the test's own room table
// solves them lap after lap, and random walks match the built-in rooms.
TEST(LightWorld, TheCodesRoomsDrawnAreTheSameWorld) {
  Env drawn("light_world", "{stochastic: false, " + kBookRoomsDrawn + "}");
  drawn.reset(21);
  Driver d{drawn};
  for (int lap = 0; lap < 8; ++lap) EXPECT_EQ(d.solve_room(), 10);
  EXPECT_EQ(drawn.spec.features[X].max, 6);  // the widest room, not the code's reported 8
  EXPECT_EQ(drawn.spec.features[Y].max, 7);
  Env book("light_world", "{variant: episodic}"), noisy("light_world", "{variant: episodic, " + kBookRoomsDrawn + "}");
  EXPECT_GT(txenv_test::expect_same_world(book, noisy, 6, 60000), 0);
}

// Two rooms of our own: room 0 (3 x 4, the door north) and a keyless room 1
// (4 x 3, the door south), visited in turn.
TEST(LightWorld, DrawnRoomsAreVisitedInTurn) {
  Env e("light_world",
        "{stochastic: false, rooms: ['#D##', 'E..L', '####', '', '#E#', '#.#', 'L.#', '#D#'], keyless_rooms: [1]}");
  EXPECT_EQ(e.spec.features[ID].max, 1);
  EXPECT_EQ(e.spec.features[X].max, 3);
  EXPECT_EQ(e.spec.features[Y].max, 3);
  for (uint64_t seed = 0; seed < 6; ++seed) {
    e.reset(seed);
    Driver d{e};
    ASSERT_EQ(ix(e, Y), 1);
    if (ix(e, X) == 2) d.go(W);
    d.go(W);  // blocked: the entry cell is not the lock or the door
    ASSERT_EQ(ix(e, X), 1);
    d.go(PICKUP);
    if (e.obs[KEY] == 0) d.go(E), d.go(PICKUP);
    ASSERT_EQ(e.obs[KEY], 1);
    while (ix(e, X) < 3) d.go(E);  // onto the lock (1, 3)
    d.go(PRESS);
    ASSERT_EQ(e.obs[LOCKED], 0);
    d.go(W), d.go(W), d.go(N);  // onto the door (2, 1)
    EXPECT_EQ(d.go(N).reward, 10);
    EXPECT_EQ(ix(e, ID), 1);
    EXPECT_EQ(ix(e, Y), 3);  // room 1's 'E'
    EXPECT_EQ(ix(e, X), 1);
    EXPECT_EQ(e.obs[KEY], 1) << "a keyless room is entered as if holding its key";
    d.go(S), d.go(S), d.go(W);  // onto the lock (1, 0)
    d.go(PRESS);
    ASSERT_EQ(e.obs[LOCKED], 0);
    d.go(E), d.go(S);  // onto the door (0, 1)
    EXPECT_EQ(d.go(S).reward, 10);
    EXPECT_EQ(ix(e, ID), 0);
    EXPECT_EQ(ix(e, Y), 1);  // room 0's 'E'
    EXPECT_EQ(ix(e, X), 0);
    EXPECT_EQ(d.total, 20);
  }
  const std::string two = "'', '#E#', '#.#', 'L.#', '#D#'";
  txenv_test::expect_refused("light_world", "{rooms: ['#D##', 'E#.L', '####', " + two + "]}", "inside the room");
  txenv_test::expect_refused("light_world", "{rooms: ['#D##', '#..L', '####', " + two + "]}", "exactly one 'L', one 'D' and one 'E'");
  txenv_test::expect_refused("light_world", "{rooms: ['LD##', 'E...', '####', " + two + "]}", "on a corner");
  txenv_test::expect_refused("light_world", "{rooms: ['#D##', 'E..L', '###', " + two + "]}", "row 2 has 3 cells");
  txenv_test::expect_refused("light_world", "{rooms: ['#D##', 'E..X', '####', " + two + "]}", "unknown wall cell 'X'");
  txenv_test::expect_refused("light_world", "{rooms: ['#D#', 'E.L']}", "smaller than 3 x 3");
  txenv_test::expect_refused("light_world", "{rooms: ['#D##', 'E..L', '####', " + two + "], keyless_rooms: [2]}",
                             "room 2 is not drawn");
  txenv_test::expect_refused("light_world", "{keyless_rooms: [1]}", "applies only to drawn rooms");
}

TEST(LightWorld, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("light_world", "{}", 9, 800);
  Env e("light_world");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
}

TEST(LightWorld, RefusesBadParameters) {
  txenv_test::expect_refused("light_world", "{variant: forever}", "variant");
  txenv_test::expect_refused("light_world", "{sensors: lidar}", "sensors");
  txenv_test::expect_refused("light_world", "{max_steps: 100}", "max_steps");  // continuing
  // The default written out (as config.resolved.yaml does) is no request for episodes.
  EXPECT_EQ(Env("light_world", "{max_steps: 2000}").spec.max_steps, 0u);
  txenv_test::expect_refused("light_world", "{variant: episodic, max_steps: -2}", "max_steps");
}

TEXPLORE_ENV_CONFORMANCE(LightWorldConformance, "light_world", "{}");
TEXPLORE_ENV_CONFORMANCE(LightWorldEpisodicConformance, "light_world", "{variant: episodic}");

// TX_ENV_EXT_TRUE_MODEL (the book's Fig. 6.8 scores models against it): every
// drawn state's outcome list is a distribution over valid observations.
TEST(LightWorldTrueModel, EveryDrawIsADistributionOverValidObservations) {
  Env e("light_world");
  ASSERT_NE(e.ref.true_model(), nullptr);
  tx::Rng rng(3);
  std::vector<double> state(17), out;
  uint32_t count = 0;
  const uint32_t most = e.ref.true_model()->max_outcomes(e.obj.c()->instance);
  for (int i = 0; i < 3000; ++i) {
    const uint32_t a = static_cast<uint32_t>(i % 6);
    e.ref.sample_transitions(rng, a, 17, state.data(), out, count);
    ASSERT_GE(count, 1u);
    ASSERT_LE(count, most);
    double total = 0;
    for (uint32_t k = 0; k < count; ++k) {
      const double* o = &out[k * 20];
      EXPECT_GT(o[0], 0.0);
      total += o[0];
      EXPECT_TRUE(o[1] == 0.0 || o[1] == 10.0) << o[1];
      EXPECT_EQ(o[2], 0.0) << "the continuing Light World never terminates";
      for (size_t f = 0; f < 17; ++f) {
        EXPECT_GE(o[3 + f], e.spec.features[f].min);
        EXPECT_LE(o[3 + f], e.spec.features[f].max);
      }
    }
    EXPECT_NEAR(total, 1.0, 1e-12) << "draw " << i;
  }
}

// The true model is step()'s own rules: in a one-room keyless world (the
// agent is as if holding the key, so the observation is the whole state),
// every transition the env makes from a state has the probability the true
// model gives it, counted over many steps.
TEST(LightWorldTrueModel, AgreesWithTheEnvsOwnSteps) {
  const std::string one_room = "{rooms: ['##D##', 'E...#', '#...L', '#####'], keyless_rooms: [0]}";
  Env e("light_world", one_room);
  tx::Rng rng(5);
  // The true model at every (state, action) it draws.
  std::map<std::pair<std::vector<double>, uint32_t>, std::map<std::vector<double>, double>> truth;
  std::vector<double> state(17), out;
  uint32_t count = 0;
  for (int i = 0; i < 20000; ++i) {
    const uint32_t a = static_cast<uint32_t>(i % 6);
    e.ref.sample_transitions(rng, a, 17, state.data(), out, count);
    auto& d = truth[{state, a}];
    if (!d.empty()) continue;
    for (uint32_t k = 0; k < count; ++k) d[std::vector<double>(&out[k * 20 + 3], &out[k * 20 + 20])] += out[k * 20];
  }
  // The env's own steps under a random policy.
  std::map<std::pair<std::vector<double>, uint32_t>, std::map<std::vector<double>, int>> seen;
  e.reset(9);
  tx::Rng policy(11);
  for (int t = 0; t < 60000; ++t) {
    const std::vector<double> s = e.obs;
    const uint32_t a = policy.index(6);
    e.step(a);
    ++seen[{s, a}][e.obs];
  }
  size_t checked = 0;
  for (const auto& [sa, counts] : seen) {
    const auto it = truth.find(sa);
    ASSERT_NE(it, truth.end()) << "the true model never draws a state the env visits (action " << sa.second << ")";
    int n = 0;
    for (const auto& [next, c] : counts) {
      n += c;
      ASSERT_TRUE(it->second.count(next)) << "a step the true model gives no chance (action " << sa.second << ")";
    }
    if (n < 400) continue;
    for (const auto& [next, p] : it->second) {  // binomial: within 5 standard deviations
      const auto c = counts.find(next);
      const double freq = c == counts.end() ? 0.0 : static_cast<double>(c->second) / n;
      EXPECT_NEAR(freq, p, 5 * std::sqrt(p * (1 - p) / n) + 1e-9);
    }
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}
