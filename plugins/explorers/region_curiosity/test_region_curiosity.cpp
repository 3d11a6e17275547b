// region_curiosity through the real ABI: a region's planning reward is its
// error curve's competence progress |mean(older window) - mean(newest)| or
// its prediction error mean(newest window), the curve starting with two
// windows of error 1, times scale, with the task reward added or replaced;
// errors in one region leave another's reward alone; the random partition
// cuts integer features between whole values only and covers the space;
// nothing to plan on and unbounded features are refused naming the key.
#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"
#include "random_regions.hpp"

namespace {

struct Fixture : txexplorer_test::Crafted {
  using Crafted::Crafted;
  tx::Object curiosity(const std::string& yaml) const { return explorer("region_curiosity", yaml); }
};

tx::PlanningReward reward_at(const tx::Object& e, double x, double y, double task = -1) {
  const double s[2] = {x, y}, next[2] = {x, y};
  return tx::ExplorerRef(e).planning_reward(txexplorer_test::step_of(s, next, task, nullptr));
}

void tell_error(const tx::Object& e, double x, double y, double error) {
  const tx::Experience exp{{x, y}, {}, 0, {x, y}, -1.0, false};
  tx::ExplorerRef(e).observe_prediction_error(exp, error);
}

TEST(RegionCuriosity, CompetenceProgressIsTheChangeOfMeanErrorBetweenTwoWindows) {
  Fixture f;
  tx::Object e = f.curiosity("{regions: 1, window: 2, scale: 3, task_reward: replace}");
  EXPECT_DOUBLE_EQ(reward_at(e, 1, 1).intrinsic, 0.0);  // [1 1 | 1 1]
  const std::vector<std::pair<double, double>> steps = {
      {0.5, 3 * (1.0 - 0.75)},  // [1 1 | 1 .5]
      {0.1, 3 * (1.0 - 0.3)},   // [1 1 | .5 .1]
      {0.1, 3 * (0.75 - 0.1)},  // [1 .5 | .1 .1]
      {0.1, 3 * (0.3 - 0.1)},   // [.5 .1 | .1 .1]
      {0.9, 3 * (0.1 - 0.5)},   // [.1 .1 | .1 .9]: a rise counts as much as a fall
      {0.9, 3 * (0.9 - 0.1)},   // [.1 .1 | .9 .9]
  };
  for (const auto& [error, expected] : steps) {
    tell_error(e, 2, 3, error);
    const tx::PlanningReward r = reward_at(e, 4, 0);
    EXPECT_NEAR(r.intrinsic, std::abs(expected), 1e-12) << "after error " << error;
    EXPECT_EQ(r.task_weight, 0.0);
  }
}

TEST(RegionCuriosity, PredictionErrorIsTheMeanOfTheNewestWindow) {
  Fixture f;
  tx::Object e = f.curiosity("{reward: prediction_error, regions: 1, window: 2, scale: 2}");
  EXPECT_DOUBLE_EQ(reward_at(e, 0, 0).intrinsic, 2.0);  // a region never seen: error 1
  tell_error(e, 1, 1, 0.5);
  EXPECT_DOUBLE_EQ(reward_at(e, 0, 0).intrinsic, 2 * 0.75);
  tell_error(e, 1, 1, 0.1);
  EXPECT_DOUBLE_EQ(reward_at(e, 0, 0).intrinsic, 2 * 0.3);
  tell_error(e, 1, 1, 0.0);
  EXPECT_DOUBLE_EQ(reward_at(e, 0, 0).intrinsic, 2 * 0.05);
  EXPECT_EQ(reward_at(e, 0, 0).task_weight, 1.0);  // task_reward: add by default
  EXPECT_DOUBLE_EQ(reward_at(e, 0, 0, -1).of(-1), -1 + 2 * 0.05);
}

// With as many regions as the 5 x 5 grid has cells, every cell is its own
// region (cuts fall between whole values only), so an error told at one
// cell moves that cell's reward and no other's.
TEST(RegionCuriosity, AnErrorMovesOnlyItsOwnRegion) {
  Fixture f;
  tx::Object e = f.curiosity("{reward: prediction_error, regions: 1000, window: 1}");
  tell_error(e, 1, 2, 0.25);
  for (int x = 0; x <= 4; ++x)
    for (int y = 0; y <= 4; ++y)
      EXPECT_DOUBLE_EQ(reward_at(e, x, y).intrinsic, x == 1 && y == 2 ? 0.25 : 1.0) << x << "," << y;
}

TEST(RegionCuriosity, RandomRegionsCoverTheSpaceAndCutIntegersBetweenWholeValues) {
  const std::vector<tx::Feature> features = {{"i", 0, 9, true}, {"c", -1, 1, false}};
  tx::Rng rng(7, 3);
  const region_curiosity::RandomRegions regions(features, 12, rng);
  ASSERT_EQ(regions.size(), 12u);
  std::set<uint32_t> seen;
  tx::Rng draw(8);
  for (int k = 0; k < 20000; ++k) {
    const double s[2] = {static_cast<double>(draw.index(10)), draw.uniform(-1, 1)};
    const uint32_t r = regions.of(s);
    ASSERT_LT(r, 12u);
    EXPECT_GE(s[0], regions.low(r, 0));
    EXPECT_LE(s[0], regions.high(r, 0));
    EXPECT_GE(s[1], regions.low(r, 1));
    EXPECT_LE(s[1], regions.high(r, 1));
    seen.insert(r);
  }
  EXPECT_EQ(seen.size(), 12u);  // no empty region on a space this coarse
  for (uint32_t r = 0; r < regions.size(); ++r)
    for (double b : {regions.low(r, 0), regions.high(r, 0)})
      EXPECT_TRUE(b == 0 || b == 9 || b - std::floor(b) == 0.5) << "integer cut at " << b;
  // Too many regions for the space: every integer value gets one, no more.
  tx::Rng rng2(7, 3);
  const region_curiosity::RandomRegions fine({{"i", 0, 9, true}}, 1000, rng2);
  EXPECT_EQ(fine.size(), 10u);
}

TEST(RegionCuriosity, NothingToPlanOnAndUnboundedFeaturesRefusedNamingTheKey) {
  auto expect_refused = [](const Fixture& f, const std::string& yaml, const std::string& key) {
    try {
      f.curiosity(yaml);
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const tx::Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
      EXPECT_NE(what.find("agent.explorer"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  expect_refused(Fixture(), "{scale: 0, task_reward: replace}", "task_reward");
  const double inf = std::numeric_limits<double>::infinity();
  const Fixture unbounded(txexplorer_test::grid_spec({"east", "north"}, -1, 0, {{"x", 0, 4, true}, {"v", -inf, inf, false}}));
  expect_refused(unbounded, "{}", "'v' has no finite bounds");
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(RegionCuriosityConformance, "region_curiosity", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(PredictionErrorConformance, "region_curiosity",
                              "{reward: prediction_error, task_reward: replace}", "light_world", "{}");
