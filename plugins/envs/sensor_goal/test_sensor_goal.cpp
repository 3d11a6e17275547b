// Sensor Goal facts from docs/domains/sensor_goal.md (book Table B.11).
#include <set>

#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {
constexpr uint32_t E = 0, W = 1, N = 2, S = 3;
enum F { X = 0, Y = 1, SN = 2, SE = 3, SS = 4, SW = 5 };
}  // namespace

TEST(SensorGoal, Spec) {
  Env e("sensor_goal");
  const std::vector<std::string> names = {"X", "Y", "SENSE-N", "SENSE-E", "SENSE-S", "SENSE-W"};
  ASSERT_EQ(e.spec.num_features(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(e.spec.features[i].name, names[i]);
    EXPECT_EQ(e.spec.features[i].min, 0);
    EXPECT_EQ(e.spec.features[i].max, 10);
    EXPECT_TRUE(e.spec.features[i].is_integer);
  }
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"EAST", "WEST", "NORTH", "SOUTH"}));
  EXPECT_EQ(e.spec.reward_min, -1);
  EXPECT_EQ(e.spec.reward_max, 2);
  EXPECT_TRUE(e.spec.episodic);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_TRUE(e.seeds().empty());
  // 121 agent cells x 121 goal cells x 4 actions = 58,564 (Table B.11).
  EXPECT_EQ(121 * 121 * e.spec.num_actions(), 58564u);
}

TEST(SensorGoal, NewRandomGoalEveryEpisode) {
  Env e("sensor_goal");
  std::set<std::pair<int, int>> goals;
  for (uint64_t s = 0; s < 6000; ++s) {
    e.reset(s);
    const int gx = int(e.obs[X] + e.obs[SE] - e.obs[SW]);
    const int gy = int(e.obs[Y] + e.obs[SN] - e.obs[SS]);
    ASSERT_TRUE(gx >= 0 && gx <= 10 && gy >= 0 && gy <= 10);
    ASSERT_FALSE(gx == e.obs[X] && gy == e.obs[Y]) << "start never on the goal";
    goals.insert({gx, gy});
  }
  EXPECT_EQ(goals.size(), 121u);
}

TEST(SensorGoal, SensorsLeadToTheGoal) {
  Env e("sensor_goal", "{stochastic: false}");
  for (uint64_t s = 0; s < 200; ++s) {
    e.reset(s);
    const int gx = int(e.obs[X] + e.obs[SE] - e.obs[SW]);
    const int gy = int(e.obs[Y] + e.obs[SN] - e.obs[SS]);
    const int manhattan = int(e.obs[SN] + e.obs[SE] + e.obs[SS] + e.obs[SW]);
    ASSERT_GT(manhattan, 0);
    int steps = 0;
    tx::StepResult r;
    do {
      // SENSE-N = max(0, gy - y), SENSE-S = max(0, y - gy), ...
      EXPECT_EQ(e.obs[SN], std::max(0, gy - int(e.obs[Y])));
      EXPECT_EQ(e.obs[SS], std::max(0, int(e.obs[Y]) - gy));
      EXPECT_EQ(e.obs[SE], std::max(0, gx - int(e.obs[X])));
      EXPECT_EQ(e.obs[SW], std::max(0, int(e.obs[X]) - gx));
      const uint32_t a = e.obs[SN] > 0 ? N : e.obs[SS] > 0 ? S : e.obs[SE] > 0 ? E : W;
      r = e.step(a);
      ++steps;
      if (!r.terminated) {
        EXPECT_EQ(r.reward, -1);
      }
    } while (!r.terminated && steps < 100);
    EXPECT_TRUE(r.terminated);
    EXPECT_EQ(r.reward, 2);
    EXPECT_EQ(steps, manhattan);
    for (int k = SN; k <= SW; ++k) EXPECT_EQ(e.obs[k], 0);
  }
}

TEST(SensorGoal, SlipFrequencies) {
  Env e("sensor_goal", "{max_steps: 400}");
  const auto st = txenv_test::move_stats(e, Y, X, {{E, {0, 1}}, {W, {0, -1}}, {N, {1, 0}}, {S, {-1, 0}}},
                                         40000, [](int y, int x) { return y > 0 && y < 10 && x > 0 && x < 10; },
                                         51);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.1, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.1, 0.01);
}

TEST(SensorGoal, OtherSizes) {
  Env e("sensor_goal", "{width: 11, height: 12}");
  EXPECT_EQ(e.spec.features[1].max, 11);
  EXPECT_EQ(e.spec.features[2].max, 11);
  EXPECT_EQ(e.spec.features[3].max, 10);
  txenv_test::expect_refused("sensor_goal", "{width: 1}", "width");
  txenv_test::expect_refused("sensor_goal", "{height: big}", "height");
}

namespace {
std::string open_grid(int rows, int cols) {
  std::string yaml = "[";
  for (int r = 0; r < rows; ++r) yaml += (r ? ", '" : "'") + std::string(static_cast<size_t>(cols), '.') + "'";
  return yaml + "]";
}
}  // namespace

TEST(SensorGoal, AnOpenLayoutIsTheDefaultWorld) {
  Env book("sensor_goal"), drawn("sensor_goal", "{layout: " + open_grid(11, 11) + "}");
  txenv_test::expect_same_spec(book, drawn);
  EXPECT_GT(txenv_test::expect_same_world(book, drawn, 5, 4000), 0);
}

// Walls block, the goal is drawn on the 'G' cells only and the start never
// on a wall.
TEST(SensorGoal, ALayoutDrawsWallsAndGoalCells) {
  Env e("sensor_goal", "{stochastic: false, layout: ['G#', '..']}");
  EXPECT_EQ(e.spec.features[X].max, 1);
  EXPECT_EQ(e.spec.features[Y].max, 1);
  std::set<std::pair<int, int>> starts;
  for (uint64_t s = 0; s < 50; ++s) {
    e.reset(s);
    starts.insert({int(e.obs[X]), int(e.obs[Y])});
    ASSERT_EQ(e.obs[Y], 0) << "starts only on the south row's floor";
    EXPECT_EQ(e.obs[SN], 1);  // the goal (0, 1) is always north-west or north
    EXPECT_EQ(e.obs[SW], e.obs[X]);
    if (e.obs[X] == 1) {
      const tx::StepResult blocked = e.step(N);  // into the wall cell
      EXPECT_EQ(e.obs[X], 1);
      EXPECT_EQ(e.obs[Y], 0);
      EXPECT_EQ(blocked.reward, -1);
      EXPECT_FALSE(blocked.terminated);
      e.step(W);
    }
    const tx::StepResult r = e.step(N);
    EXPECT_TRUE(r.terminated);
    EXPECT_EQ(r.reward, 2);
  }
  EXPECT_EQ(starts.size(), 2u);
  txenv_test::expect_refused("sensor_goal", "{layout: ['G.'], width: 3}", "disagrees with the layout's 2 columns");
  txenv_test::expect_refused("sensor_goal", "{layout: ['G#']}", "at least two floor cells");
  txenv_test::expect_refused("sensor_goal", "{layout: ['G.', 'x.']}", "unknown cell 'x'");
}

TEST(SensorGoal, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("sensor_goal", "{}", 9, 500);
  Env e("sensor_goal");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 3000);
}

TEXPLORE_ENV_CONFORMANCE(SensorGoalConformance, "sensor_goal", "{}");
