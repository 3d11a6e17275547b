// Fuel World through the real ABI, checked against docs/domains/fuel_world.md.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "../common/env_testing.hpp"
#include "texplore/conformance.hpp"

TEXPLORE_ENV_CONFORMANCE(FuelWorldConformance, "fuel_world", "{}");
TEXPLORE_ENV_CONFORMANCE(FuelWorldCodeConformance, "fuel_world",
                         "{variation: high, empty_tank: code, action_order: code, seeds: code}");

namespace {

using txenv_test::Env;
using V3 = std::vector<double>;
using P = std::pair<int, int>;

std::string yaml(int row, int col, int fuel, const std::string& extra = "") {
  return "{stochastic: false, start: [" + std::to_string(row) + ", " + std::to_string(col) + ", " +
         std::to_string(fuel) + "]" + (extra.empty() ? "" : ", " + extra) + "}";
}

// One deterministic step from (row, col, fuel) with the named action.
std::pair<V3, tx::StepResult> step_from(int row, int col, int fuel, const std::string& action,
                                        const std::string& extra = "") {
  Env env("fuel_world", yaml(row, col, fuel, extra));
  env.reset(1);
  const tx::StepResult r = env.step(env.action(action));
  return {env.obs, r};
}

TEST(FuelWorld, SpecMatchesDomainsMd) {
  Env env("fuel_world");
  const tx::EnvSpec& s = env.spec;
  EXPECT_EQ(s.name, "fuel_world");
  ASSERT_EQ(s.num_features(), 3u);
  EXPECT_EQ(s.features[0].name, "ROW");
  EXPECT_EQ(s.features[0].min, 0);
  EXPECT_EQ(s.features[0].max, 20);
  EXPECT_EQ(s.features[1].name, "COL");
  EXPECT_EQ(s.features[1].min, 0);
  EXPECT_EQ(s.features[1].max, 30);
  EXPECT_EQ(s.features[2].name, "FUEL");
  EXPECT_EQ(s.features[2].min, 0);  // book: the tank is empty at 0
  EXPECT_EQ(s.features[2].max, 60);
  for (const auto& f : s.features) EXPECT_TRUE(f.is_integer);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"NORTH", "EAST", "SOUTH", "WEST", "NORTHEAST",
                                                 "SOUTHEAST", "SOUTHWEST", "NORTHWEST"}));
  EXPECT_EQ(s.reward_min, -400);
  EXPECT_EQ(s.reward_max, 0);
  EXPECT_EQ(s.discount, 0.99);
  EXPECT_TRUE(s.episodic);
  EXPECT_EQ(s.max_steps, 1000u);
  EXPECT_EQ(s.action_rate_hz, 10);
  const tx::EnvSpec code = Env("fuel_world", "{empty_tank: code, action_order: code}").spec;
  EXPECT_EQ(code.features[2].min, -1);  // the code reports [-1, 60]
  EXPECT_EQ(code.actions, (std::vector<std::string>{"NORTH", "NORTHEAST", "EAST", "SOUTHEAST",
                                                    "SOUTH", "SOUTHWEST", "WEST", "NORTHWEST"}));
}

TEST(FuelWorld, StationCostsByColumnAndRow) {
  struct Variant {
    std::string name;
    double base20, a20, base0, a0;
  };
  for (const Variant& v : {Variant{"low", -18, 1, -21, 1}, Variant{"high", -10, 5, -13, 5}}) {
    for (int row : {0, 20}) {
        for (int col = 0; col <= 30; ++col) {
        Env at("fuel_world", yaml(row, col, 30, "variation: " + v.name));
        // Every action from a station row pays R(x), whatever its direction.
        for (const char* a : {"EAST", "WEST", "NORTH", "SOUTH", "NORTHEAST", "SOUTHWEST"}) {
          at.reset(1);
          const tx::StepResult r = at.step(at.action(a));
          const double expected = row == 20 ? v.base20 - (col % 5) * v.a20 : v.base0 - (col % 5) * v.a0;
          EXPECT_EQ(r.reward, expected) << v.name << " row " << row << " col " << col << " " << a;
          EXPECT_EQ(at.obs[2], 30 - 1 + 20);  // refuelled by 20 when acting from the station
        }
      }
    }
  }
  // Columns that are multiples of 5 are the cheapest stations.
  EXPECT_EQ(step_from(20, 10, 30, "EAST").second.reward, -18);
  EXPECT_EQ(step_from(0, 15, 30, "EAST").second.reward, -21);
  EXPECT_EQ(step_from(20, 14, 30, "EAST", "variation: high").second.reward, -30);
  EXPECT_EQ(step_from(0, 4, 30, "EAST", "variation: high").second.reward, -33);
}

// The station costs, the goal and the tank without recompiling; the book's
// numbers written out are the book's world.
TEST(FuelWorld, StationCostsGoalAndTankAreParameters) {
  Env low("fuel_world"), low_drawn("fuel_world", "{station_costs: [-21, -18, 1]}");
  EXPECT_GT(txenv_test::expect_same_world(low, low_drawn, 3, 20000), 0);
  Env high("fuel_world", "{variation: high}"), high_drawn("fuel_world", "{station_costs: [-13, -10, 5]}");
  EXPECT_GT(txenv_test::expect_same_world(high, high_drawn, 3, 20000), 0);
  EXPECT_EQ(step_from(0, 3, 30, "EAST", "station_costs: [-7, -2, 0.5]").second.reward, -8.5);
  EXPECT_EQ(step_from(20, 4, 30, "EAST", "station_costs: [-7, -2, 0.5]").second.reward, -4);
  // A goal two steps east of the start.
  Env goal("fuel_world", yaml(5, 1, 30, "goal: [5, 3]"));
  goal.reset(1);
  EXPECT_FALSE(goal.step(goal.action("EAST")).terminated);
  const tx::StepResult at_goal = goal.step(goal.action("EAST"));
  EXPECT_TRUE(at_goal.terminated);
  EXPECT_EQ(at_goal.reward, -1);
  EXPECT_FALSE(step_from(11, 23, 30, "EAST", "goal: [5, 3]").second.terminated) << "(11, 24) is no goal now";
  // A smaller tank and refuel.
  const std::string tank = "max_fuel: 30, refuel: 5";
  EXPECT_EQ(Env("fuel_world", "{" + tank + "}").spec.features[2].max, 30);
  EXPECT_EQ(step_from(0, 0, 28, "EAST", tank).first[2], 30);
  EXPECT_EQ(step_from(0, 0, 20, "EAST", tank).first[2], 24);
  for (const tx::Experience& seed : Env("fuel_world", "{" + tank + "}").seeds()) {
    EXPECT_LE(seed.state[2], 30) << "seeds stay inside the tank";
    EXPECT_LE(seed.next_state[2], 30);
  }
  txenv_test::expect_refused("fuel_world", "{station_costs: [1, 2]}", "expected [ROW 0 base, ROW 20 base, a]");
  txenv_test::expect_refused("fuel_world", "{variation: high, station_costs: [1, 2, 3]}", "'high' conflicts with station_costs");
  txenv_test::expect_refused("fuel_world", "{goal: [0, 5]}", "off the station rows");
  txenv_test::expect_refused("fuel_world", "{goal: [5]}", "expected [ROW, COL]");
  txenv_test::expect_refused("fuel_world", "{goal: [5, 3], start: [5, 3, 20]}", "may not be the goal (5, 3)");
  txenv_test::expect_refused("fuel_world", "{max_fuel: 10}", "max_fuel");
  txenv_test::expect_refused("fuel_world", "{max_fuel: 30, start: [5, 3, 40]}", "FUEL must lie in 1..30");
}

TEST(FuelWorld, VerifiedCodeExamples) {
  // Checked on the code: (0, 26, 32) NORTH: r = -22, FUEL 51 (an NE slip gave (1, 27)).
  auto [o1, r1] = step_from(0, 26, 32, "NORTH");
  EXPECT_EQ(r1.reward, -22);
  EXPECT_EQ(o1, (V3{1, 26, 51}));
  auto [o1b, r1b] = step_from(0, 26, 32, "NORTHEAST");
  EXPECT_EQ(r1b.reward, -22);  // the station cost does not depend on the direction
  EXPECT_EQ(o1b, (V3{1, 27, 51}));
  // (20, 11, 15) NORTH: r = -19, stays at (20, 11) with FUEL 34.
  auto [o2, r2] = step_from(20, 11, 15, "NORTH");
  EXPECT_EQ(r2.reward, -19);
  EXPECT_EQ(o2, (V3{20, 11, 34}));
}

TEST(FuelWorld, FuelIsCappedAtSixty) {
  EXPECT_EQ(step_from(0, 3, 55, "NORTH").first[2], 60);
  EXPECT_EQ(step_from(20, 3, 41, "SOUTH").first[2], 60);
  EXPECT_EQ(step_from(20, 3, 40, "SOUTH").first[2], 59);
}

TEST(FuelWorld, MoveCostsAndBorders) {
  auto [o, r] = step_from(10, 10, 30, "NORTH");
  EXPECT_EQ(o, (V3{11, 10, 29}));
  EXPECT_EQ(r.reward, -1);
  std::tie(o, r) = step_from(10, 10, 30, "SOUTHWEST");
  EXPECT_EQ(o, (V3{9, 9, 29}));
  EXPECT_DOUBLE_EQ(r.reward, -1.4);
  std::tie(o, r) = step_from(10, 10, 30, "EAST");
  EXPECT_EQ(o, (V3{10, 11, 29}));
  std::tie(o, r) = step_from(10, 10, 30, "WEST");
  EXPECT_EQ(o, (V3{10, 9, 29}));
  std::tie(o, r) = step_from(10, 10, 30, "SOUTH");
  EXPECT_EQ(o, (V3{9, 10, 29}));
  // A diagonal into the border slides along it; its cost stays the diagonal's.
  std::tie(o, r) = step_from(19, 30, 30, "NORTHEAST");
  EXPECT_EQ(o, (V3{20, 30, 29}));
  EXPECT_DOUBLE_EQ(r.reward, -1.4);
  std::tie(o, r) = step_from(5, 0, 30, "NORTHWEST");
  EXPECT_EQ(o, (V3{6, 0, 29}));
  std::tie(o, r) = step_from(5, 30, 30, "EAST");
  EXPECT_EQ(o, (V3{5, 30, 29}));
  EXPECT_EQ(r.reward, -1);
  // Station cost added instead of replacing.
  EXPECT_DOUBLE_EQ(step_from(20, 12, 30, "NORTHWEST", "station_cost: add").second.reward, -20 - 1.4);
  EXPECT_DOUBLE_EQ(step_from(0, 12, 30, "EAST", "station_cost: add").second.reward, -23 - 1.0);
}

TEST(FuelWorld, NoiseIsPointEightToTheChosenDirectionPointOneToEachNeighbour) {
  Env env("fuel_world", "{start: [10, 10, 50]}");
  std::map<std::pair<int, int>, int> counts;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i));
    const tx::StepResult r = env.step(env.action("NORTH"));
    const std::pair<int, int> cell{static_cast<int>(env.obs[0]), static_cast<int>(env.obs[1])};
    ++counts[cell];
    // The move cost follows the executed direction.
    EXPECT_DOUBLE_EQ(r.reward, cell == std::make_pair(11, 10) ? -1.0 : -1.4);
  }
  EXPECT_NEAR(counts[P(11, 10)] / double(kN), 0.8, 0.01);
  EXPECT_NEAR(counts[P(11, 11)] / double(kN), 0.1, 0.01);
  EXPECT_NEAR(counts[P(11, 9)] / double(kN), 0.1, 0.01);
  EXPECT_EQ(counts.size(), 3u);
  // NORTHWEST's neighbours wrap around to NORTH and WEST.
  counts.clear();
  for (int i = 0; i < kN; ++i) {
    env.reset(static_cast<uint64_t>(i) + 777777);
    env.step(env.action("NORTHWEST"));
    ++counts[{static_cast<int>(env.obs[0]), static_cast<int>(env.obs[1])}];
  }
  EXPECT_NEAR(counts[P(11, 9)] / double(kN), 0.8, 0.01);
  EXPECT_NEAR(counts[P(11, 10)] / double(kN), 0.1, 0.01);
  EXPECT_NEAR(counts[P(10, 9)] / double(kN), 0.1, 0.01);
  EXPECT_EQ(counts.size(), 3u);
}

TEST(FuelWorld, RunningOutOfFuel) {
  // Book: the step on which FUEL reaches 0 pays -400 and ends the episode.
  auto [o, r] = step_from(10, 10, 1, "EAST");
  EXPECT_EQ(o[2], 0);
  EXPECT_EQ(r.reward, -400);
  EXPECT_TRUE(r.terminated);
  // Code: the agent may act at 0 and dies at -1.
  Env env("fuel_world", yaml(10, 10, 1, "empty_tank: code"));
  env.reset(1);
  r = env.step(0);
  EXPECT_EQ(env.obs[2], 0);
  EXPECT_EQ(r.reward, -1);
  EXPECT_FALSE(r.terminated);
  r = env.step(0);
  EXPECT_EQ(env.obs[2], -1);
  EXPECT_EQ(r.reward, -400);
  EXPECT_TRUE(r.terminated);
  // A station saves an agent on its last unit of fuel.
  std::tie(o, r) = step_from(20, 10, 1, "SOUTH");
  EXPECT_EQ(o[2], 20);
  EXPECT_EQ(r.reward, -18);
  EXPECT_FALSE(r.terminated);
}

TEST(FuelWorld, GoalPaysTheMoveCostAndTerminates) {
  auto [o, r] = step_from(11, 23, 20, "EAST");
  EXPECT_EQ(o, (V3{11, 24, 19}));
  EXPECT_EQ(r.reward, -1);
  EXPECT_TRUE(r.terminated);
  std::tie(o, r) = step_from(10, 23, 20, "NORTHEAST");
  EXPECT_EQ(o, (V3{11, 24, 19}));
  EXPECT_DOUBLE_EQ(r.reward, -1.4);
  EXPECT_TRUE(r.terminated);
}

TEST(FuelWorld, StartDistribution) {
  Env env("fuel_world");
  std::set<int> rows, cols, fuels;
  for (uint64_t i = 0; i < 5000; ++i) {
    env.reset(i);
    rows.insert(static_cast<int>(env.obs[0]));
    cols.insert(static_cast<int>(env.obs[1]));
    fuels.insert(static_cast<int>(env.obs[2]));
  }
  EXPECT_EQ(rows, (std::set<int>{7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(cols, (std::set<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(fuels, (std::set<int>{14, 15, 16, 17, 18}));
}

TEST(FuelWorld, CapTruncates) {
  Env env("fuel_world", "{stochastic: false, start: [20, 0, 30], max_steps: 4}");
  env.reset(1);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(env.step(env.action("NORTH")).truncated);
  const tx::StepResult r = env.step(env.action("NORTH"));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

void check_seed_block(const std::vector<tx::Experience>& seeds, size_t first, bool code_tank) {
  // Goal: unchanged, r = 0, terminal.
  const tx::Experience& g = seeds[first];
  EXPECT_EQ(g.state[0], 11);
  EXPECT_EQ(g.state[1], 24);
  EXPECT_GE(g.state[2], 2);
  EXPECT_LE(g.state[2], 40);
  EXPECT_EQ(g.next_state, g.state);
  EXPECT_EQ(g.reward, 0);
  EXPECT_TRUE(g.terminal);
  // Stations: ROW 0 then ROW 20, r = the station cost, refuelled.
  for (int k = 0; k < 2; ++k) {
    const tx::Experience& s = seeds[first + 1 + k];
    const int row = k == 0 ? 0 : 20;
    EXPECT_EQ(s.state[0], row);
    EXPECT_GE(s.state[1], 1);
    EXPECT_LE(s.state[1], 29);
    const int col = static_cast<int>(s.state[1]);
    EXPECT_EQ(s.reward, (row == 20 ? -18 : -21) - col % 5);
    EXPECT_EQ(s.next_state[2], std::min(60.0, s.state[2] - 1 + 20));
    EXPECT_FALSE(s.terminal);
  }
  // Out of fuel.
  const tx::Experience& d = seeds[first + 3];
  EXPECT_GE(d.state[0], 1);
  EXPECT_LE(d.state[0], 19);
  EXPECT_GE(d.state[1], 1);
  EXPECT_LE(d.state[1], 22);
  EXPECT_EQ(d.state[2], code_tank ? 0 : 1);
  EXPECT_EQ(d.next_state[2], code_tank ? -1 : 0);
  EXPECT_EQ(d.reward, -400);
  EXPECT_TRUE(d.terminal);
}

TEST(FuelWorld, Seeds) {
  const auto book = Env("fuel_world").seeds();
  ASSERT_EQ(book.size(), 8u);
  check_seed_block(book, 0, false);
  check_seed_block(book, 4, false);
  const auto code = Env("fuel_world", "{seeds: code, empty_tank: code}").seeds();
  ASSERT_EQ(code.size(), 4u);
  check_seed_block(code, 0, true);
  EXPECT_TRUE(Env("fuel_world", "{seeds: none}").seeds().empty());
}

TEST(FuelWorld, BadParametersAreRefused) {
  txenv_test::expect_refused("fuel_world", "{variation: medium}", "variation");
  txenv_test::expect_refused("fuel_world", "{start: [11, 24, 20]}", "start");
  txenv_test::expect_refused("fuel_world", "{start: [21, 0, 20]}", "start");
  txenv_test::expect_refused("fuel_world", "{start: [5, 5, 61]}", "start");
  txenv_test::expect_refused("fuel_world", "{start: [5, 5, 0]}", "start");  // empty under the book rule
  txenv_test::expect_refused("fuel_world", "{start: [5, 5]}", "start");
  txenv_test::expect_refused("fuel_world", "{empty_tank: never}", "empty_tank");
  txenv_test::expect_refused("fuel_world", "{station_cost: free}", "station_cost");
  txenv_test::expect_refused("fuel_world", "{deterministic: true}", "deterministic");
}

}  // namespace
