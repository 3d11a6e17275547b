// The phased explorer through the real ABI: the planning reward and the
// action choice are the first phase's for explore_episodes episodes and the
// second's after; it asks the model for both phases' statistics; it passes
// the model's prediction errors on to a phase that wants them (and says it
// wants none when no phase does); a phase with objectives is refused
// naming its place.
#include <gtest/gtest.h>

#include <string>

#include "../common/explorer_testing.hpp"

namespace {

struct Fixture : txexplorer_test::Crafted {
  tx::Object phased(const std::string& yaml) const { return explorer("phased", yaml); }
};

tx::PlanningReward reward_of(const tx::Object& e, const tx::ModelStats* st, double task = -1) {
  const double s[2] = {1, 1}, next[2] = {2, 1};
  return tx::ExplorerRef(e).planning_reward(txexplorer_test::step_of(s, next, task, st));
}

TEST(Phased, FirstPhaseForExploreEpisodesThenTheSecond) {
  Fixture f;
  tx::Object e = f.phased("{explore: {name: vanir, params: {v: 2, n: 3, task_reward: replace}}, explore_episodes: 2}");
  const tx::ExplorerRef ref(e);
  const tx::ModelStats st{5, 0.4, 0.25, 0.5, 3};
  for (int episode = 0; episode < 2; ++episode) {
    const tx::PlanningReward r = reward_of(e, &st);
    EXPECT_EQ(r.task_weight, 0.0) << "episode " << episode;
    EXPECT_DOUBLE_EQ(r.intrinsic, 2 * 0.25 + 3 * 0.5) << "episode " << episode;
    ref.episode_end(0);
  }
  const tx::PlanningReward after = reward_of(e, &st);  // greedy: the task reward alone
  EXPECT_EQ(after.task_weight, 1.0);
  EXPECT_EQ(after.intrinsic, 0.0);
  EXPECT_DOUBLE_EQ(after.of(-1), -1.0);
  ref.episode_end(0);
  EXPECT_EQ(reward_of(e, &st).task_weight, 1.0) << "stays in the second phase";
}

TEST(Phased, ChoosesWithThePhasesExplorer) {
  Fixture f;
  // epsilon 1: uniform whatever the values; greedy after: always the best.
  tx::Object e = f.phased("{explore: {name: epsilon_greedy, params: {epsilon: 1.0}}}");
  const tx::ExplorerRef ref(e);
  const double s[2] = {0, 0}, values[2] = {0.0, 1.0};
  tx::Rng rng(9);
  int zeros = 0;
  for (int i = 0; i < 400; ++i) zeros += ref.choose(s, values, 2, rng) == 0 ? 1 : 0;
  EXPECT_GT(zeros, 150);
  EXPECT_LT(zeros, 250);
  ref.episode_end(0);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(ref.choose(s, values, 2, rng), 1u);
}

TEST(Phased, AsksForBothPhasesStatistics) {
  Fixture f;
  tx::Object e = f.phased("{explore: {name: vanir, params: {v: 1, n: 0}}, then: {name: vanir, params: {v: 0, n: 5}}}");
  EXPECT_EQ(tx::ExplorerRef(e).planning_reward_ext()->stats_needed(e.c()->instance),
            TX_STATS_DISAGREEMENT | TX_STATS_NOVELTY);
}

TEST(Phased, PassesPredictionErrorsToAPhaseThatWantsThem) {
  Fixture f;
  tx::Object e = f.phased(
      "{explore: {name: region_curiosity, params: {reward: prediction_error, regions: 1, window: 1, "
      "task_reward: replace}}}");
  const tx::ExplorerRef ref(e);
  EXPECT_TRUE(ref.wants_prediction_errors());
  EXPECT_DOUBLE_EQ(reward_of(e, nullptr).intrinsic, 1.0);
  ref.observe_prediction_error(tx::Experience{{3, 3}, {}, 1, {3, 4}, -1.0, false}, 0.25);
  EXPECT_DOUBLE_EQ(reward_of(e, nullptr).intrinsic, 0.25);
  tx::Object plain = f.phased("{}");
  EXPECT_FALSE(tx::ExplorerRef(plain).wants_prediction_errors()) << "no phase wants them";
}

TEST(Phased, APhaseWithObjectivesRefusedNamingItsPlace) {
  Fixture f;
  try {
    f.phased("{then: leo}");
    ADD_FAILURE() << "accepted LEO as a phase";
  } catch (const tx::Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("agent.explorer"), std::string::npos) << what;
    EXPECT_NE(what.find("then"), std::string::npos) << what;
    EXPECT_NE(what.find("objectives or a model view"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(PhasedConformance, "phased",
                              "{explore: {name: vanir, params: {task_reward: replace}}}", "light_world", "{}");
