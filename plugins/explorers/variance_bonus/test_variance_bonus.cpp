// The variance_bonus explorer through the real ABI: its bonus is exactly v
// times the model's disagreement D(s, a) (Eq. 19) of a real TEXPLORE forest
// model, both as the 1.0 planning_bonus and as the planning reward it
// declares; `measure: variance` is Eq. 17's variance over n + 1; it declares
// the statistic it reads (none for v = 0); and it chooses greedily.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"

namespace {

using Fixture = txexplorer_test::Crafted;

tx::Experience step(double x, double y, uint32_t a, double nx, double ny) {
  return {{x, y}, {}, a, {nx, ny}, -1.0, false};
}

// A forest trained on a slippery east move, so its trees disagree there.
tx::Object trained_forest(Fixture& f) {
  tx::Object model = f.create(TX_KIND_MODEL, "texplore_model",
                              "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6}}}", 7);
  std::vector<tx::Experience> exps;
  for (int i = 0; i < 6; ++i) {
    exps.push_back(step(1, 1, 0, 2, 1));
    exps.push_back(step(1, 1, 0, 1, 1));
    exps.push_back(step(3, 2, 1, 3, 3));
  }
  tx::ModelRef(model).update(exps);
  return model;
}

TEST(VarianceBonus, BonusIsVTimesTheForestsDisagreement) {
  Fixture f;
  tx::Object model = trained_forest(f);
  const tx::ModelRef M(model);
  const double s[2] = {1, 1};
  const tx::ModelStats st = M.stats(s, nullptr, 0, 0);
  ASSERT_EQ(st.members, 5u);
  ASSERT_GT(st.disagreement, 0.0) << "the trees must disagree for the test to mean anything";
  for (double v : {1.0, 10.0, -2.5}) {
    tx::Object e = f.create(TX_KIND_EXPLORER, "variance_bonus", "{v: " + std::to_string(v) + "}");
    const tx::ExplorerRef E(e);
    EXPECT_DOUBLE_EQ(E.planning_bonus(st), v * st.disagreement) << "v " << v;
    const double next[2] = {2, 1};
    const tx::PlanningReward r = E.planning_reward(txexplorer_test::step_of(s, next, -1, &st));
    EXPECT_EQ(r.task_weight, 1.0);
    EXPECT_DOUBLE_EQ(r.intrinsic, v * st.disagreement);
    EXPECT_DOUBLE_EQ(r.of(-1), -1 + v * st.disagreement);
    // What a planner computes for the step, through the SDK's one rule.
    const tx::RewardShaping shaping(E);
    ASSERT_TRUE(shaping.active());
    ASSERT_TRUE(shaping.needs_stats());
    EXPECT_DOUBLE_EQ(shaping.reward(&st, s, nullptr, 0, 0, next, -1, false), -1 + v * st.disagreement);
  }
}

TEST(VarianceBonus, VarianceMeasureIsEquation17OverNPlusOne) {
  Fixture f;
  tx::ModelStats st;
  st.members = 5;
  st.variance = 0.75;
  st.disagreement = 123;
  tx::Object e = f.create(TX_KIND_EXPLORER, "variance_bonus", "{v: 4, measure: variance}");
  // n = 2 state features: v / (n + 1) * variance.
  EXPECT_DOUBLE_EQ(tx::ExplorerRef(e).planning_bonus(st), 4.0 / 3.0 * 0.75);
}

TEST(VarianceBonus, DeclaresTheStatisticItReads) {
  Fixture f;
  auto needed = [&](const std::string& yaml) {
    tx::Object e = f.create(TX_KIND_EXPLORER, "variance_bonus", yaml);
    const auto* ext = tx::ExplorerRef(e).planning_reward_ext();
    EXPECT_NE(ext, nullptr);
    return ext ? ext->stats_needed(e.c()->instance) : 0u;
  };
  EXPECT_EQ(needed("{}"), TX_STATS_DISAGREEMENT);
  EXPECT_EQ(needed("{measure: variance}"), TX_STATS_VARIANCE);
  EXPECT_EQ(needed("{v: 0}"), 0u);
}

TEST(VarianceBonus, ChoosesGreedily) {
  Fixture f;
  tx::Object e = f.create(TX_KIND_EXPLORER, "variance_bonus", "{v: 10}");
  const double values[2] = {-3, 2};
  const double s[2] = {0, 0};
  tx::Rng rng(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(tx::ExplorerRef(e).choose(s, values, 2, rng), 1u);
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(VarianceBonusConformance, "variance_bonus", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(VarianceBonusVarianceConformance, "variance_bonus", "{v: -3, measure: variance}",
                              "fuel_world", "{}");
