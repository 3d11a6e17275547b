// The vanir explorer through the real ABI: its planning reward is
// v D(s, a) + n delta(s, a) + u [unvisited] (Alg. 6.2 line 29) on a real
// TEXPLORE forest model's statistics, added to or replacing the task reward;
// it declares exactly the statistics its non-zero coefficients read; the
// 1.0 planning bonus is offered only when the task reward is kept; and all
// coefficients 0 without the task reward is refused naming the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"

namespace {

struct Fixture : txexplorer_test::Crafted {
  tx::Object vanir(const std::string& yaml) const { return explorer("vanir", yaml); }
};

tx::PlanningReward reward_of(const tx::Object& e, const tx::ModelStats& st, double task = -1) {
  const double s[2] = {1, 1}, next[2] = {2, 1};
  return tx::ExplorerRef(e).planning_reward(txexplorer_test::step_of(s, next, task, &st));
}

TEST(Vanir, IntrinsicRewardIsAlgorithm62Line29) {
  Fixture f;
  const tx::ModelStats seen{5, 0.4, 0.25, 0.5, 3};
  const tx::ModelStats unseen{5, 0.4, 0.25, 0.5, 0};
  tx::Object e = f.vanir("{v: 2, n: 3, u: 7}");
  EXPECT_DOUBLE_EQ(reward_of(e, seen).intrinsic, 2 * 0.25 + 3 * 0.5);
  EXPECT_DOUBLE_EQ(reward_of(e, unseen).intrinsic, 2 * 0.25 + 3 * 0.5 + 7);
  EXPECT_EQ(reward_of(e, seen).task_weight, 1.0);
  EXPECT_DOUBLE_EQ(tx::ExplorerRef(e).planning_bonus(unseen), 2 * 0.25 + 3 * 0.5 + 7);
  // Book defaults v = 1, n = 5, u = 0.
  tx::Object d = f.vanir("{}");
  EXPECT_DOUBLE_EQ(reward_of(d, unseen).intrinsic, 0.25 + 5 * 0.5);
}

TEST(Vanir, ReplaceDropsTheTaskRewardAndTheBonus) {
  Fixture f;
  const tx::ModelStats st{5, 0.4, 0.25, 0.5, 3};
  tx::Object e = f.vanir("{v: 1, n: 5, task_reward: replace}");
  const tx::PlanningReward r = reward_of(e, st, -1);
  EXPECT_EQ(r.task_weight, 0.0);
  EXPECT_DOUBLE_EQ(r.of(-1), 0.25 + 2.5);
  // A planner that only adds bonuses to the task reward would get it wrong.
  EXPECT_TRUE(tx::ExplorerRef(e).planning_reward_ext() != nullptr);
  const tx::RewardShaping shaping{tx::ExplorerRef(e)};
  const double s[2] = {1, 1}, next[2] = {2, 1};
  EXPECT_DOUBLE_EQ(shaping.reward(&st, s, nullptr, 0, 0, next, -1, false), 2.75);
}

// Sec. 6.2.2's R-MAX-style reward: u, and the end of the simulated
// trajectory, while the state-action has fewer than m visits.
TEST(Vanir, RmaxStyleRewardEndsBelowMVisits) {
  Fixture f;
  tx::Object e = f.vanir("{v: 0, n: 0, u: 10, m: 3, unvisited_ends: true, task_reward: replace}");
  for (double visits : {0.0, 1.0, 2.0}) {
    const tx::PlanningReward r = reward_of(e, tx::ModelStats{5, 0.4, 0.25, 0.5, visits});
    EXPECT_DOUBLE_EQ(r.intrinsic, 10.0) << visits;
    EXPECT_TRUE(r.ends) << visits;
    EXPECT_EQ(r.task_weight, 0.0);
  }
  const tx::PlanningReward known = reward_of(e, tx::ModelStats{5, 0.4, 0.25, 0.5, 3});
  EXPECT_DOUBLE_EQ(known.intrinsic, 0.0);
  EXPECT_FALSE(known.ends);
  // Without unvisited_ends nothing ends; m still sets the threshold.
  tx::Object open = f.vanir("{v: 0, n: 0, u: 10, m: 3}");
  EXPECT_FALSE(reward_of(open, tx::ModelStats{5, 0.4, 0.25, 0.5, 1}).ends);
  EXPECT_DOUBLE_EQ(reward_of(open, tx::ModelStats{5, 0.4, 0.25, 0.5, 2}).intrinsic, 10.0);
  // A bonus-only planner could not end the trajectory: no bonus offered.
  tx::Object added = f.vanir("{v: 0, n: 0, u: 10, m: 3, unvisited_ends: true}");
  EXPECT_EQ(tx::ExplorerRef(added).planning_bonus(tx::ModelStats{5, 0.4, 0.25, 0.5, 0}), 0.0);
}

TEST(Vanir, RewardOfARealForestModelsStatistics) {
  Fixture f;
  tx::Object model = f.create(TX_KIND_MODEL, "texplore_model",
                              "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6}}}", 3);
  std::vector<tx::Experience> exps;
  for (int i = 0; i < 6; ++i) {
    exps.push_back({{1, 1}, {}, 0, {2, 1}, -1.0, false});
    exps.push_back({{1, 1}, {}, 0, {1, 1}, -1.0, false});
  }
  tx::ModelRef(model).update(exps);
  const double far[2] = {4, 4};
  const tx::ModelStats st = tx::ModelRef(model).stats(far, nullptr, 0, 1);
  EXPECT_GT(st.novelty, 0.0);  // action 1 was never taken: every feature is novel
  EXPECT_EQ(st.visits, 0.0);
  tx::Object e = f.vanir("{v: 5, n: 5, u: 5}");
  EXPECT_DOUBLE_EQ(reward_of(e, st).intrinsic, 5 * st.disagreement + 5 * st.novelty + 5);
}

TEST(Vanir, DeclaresTheStatisticsItsCoefficientsRead) {
  Fixture f;
  auto needed = [&](const std::string& yaml) {
    tx::Object e = f.vanir(yaml);
    return tx::ExplorerRef(e).planning_reward_ext()->stats_needed(e.c()->instance);
  };
  EXPECT_EQ(needed("{v: 5, n: 0}"), TX_STATS_DISAGREEMENT);
  EXPECT_EQ(needed("{v: 0, n: 5}"), TX_STATS_NOVELTY);
  EXPECT_EQ(needed("{v: 0, n: 0, u: 5}"), TX_STATS_VISITS);
  EXPECT_EQ(needed("{v: 80, n: 80}"), TX_STATS_DISAGREEMENT | TX_STATS_NOVELTY);
  EXPECT_EQ(needed("{v: 0, n: 0}"), 0u);
}

TEST(Vanir, NothingToPlanOnRefusedNamingTheKey) {
  Fixture f;
  try {
    f.vanir("{v: 0, n: 0, u: 0, task_reward: replace}");
    ADD_FAILURE() << "accepted all coefficients 0 without the task reward";
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("agent.explorer"), std::string::npos) << what;
    EXPECT_NE(what.find("task_reward"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // With the task reward kept it is plain greedy TEXPLORE.
  tx::Object greedy = f.vanir("{v: 0, n: 0}");
  EXPECT_FALSE(tx::ExplorerRef(greedy).has_bonus() &&
               tx::ExplorerRef(greedy).planning_bonus(tx::ModelStats{5, 1, 1, 1, 0}) != 0.0);
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(VanirConformance, "vanir", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(VanirReplaceConformance, "vanir", "{v: 80, n: 80, u: 5, task_reward: replace}",
                              "light_world", "{}");
