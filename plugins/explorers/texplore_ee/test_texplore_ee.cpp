// The texplore_ee explorer through the real ABI: two objectives (exploit on
// the task reward, explore on 1.0 for the least-visited state-actions), the
// switch to exploring exactly below V_min (Alg. 6.1 line 6), the visit level
// rising only when nothing at it is reachable, and V_min required.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"

namespace {

struct Ee {
  txexplorer_test::Crafted crafted{txexplorer_test::grid_spec({"east", "north", "west"}, -10, 20)};
  tx::Object object;
  explicit Ee(const std::string& yaml) : object(crafted.explorer("texplore_ee", yaml)) {}
  tx::ExplorerRef ref() const { return tx::ExplorerRef(object); }
  // values: exploit row, then explore row.
  uint32_t act(const std::vector<double>& exploit, const std::vector<double>& explore, uint64_t seed = 3) const {
    std::vector<double> v = exploit;
    v.insert(v.end(), explore.begin(), explore.end());
    tx::Rng rng(seed);
    const double s[2] = {0, 0};
    return ref().act(s, v.data(), 2, 3, rng);
  }
  tx::PlanningReward reward(uint32_t objective, double visits, double task = -1) const {
    tx::ModelStats st;
    st.visits = visits;
    const double s[2] = {1, 1}, next[2] = {2, 1};
    return ref().objective_reward(objective, txexplorer_test::step_of(s, next, task, &st));
  }
};

TEST(TexploreEe, TwoObjectivesExploitOnTheTaskExploreOnTheLeastVisited) {
  Ee e("{v_min: -10}");
  ASSERT_NE(e.ref().objectives_ext(), nullptr);
  EXPECT_EQ(e.ref().num_objectives(), 2u);
  EXPECT_EQ(e.ref().objective_stats_needed(0), 0u);
  EXPECT_EQ(e.ref().objective_stats_needed(1), TX_STATS_VISITS);
  const tx::PlanningReward exploit = e.reward(0, 0, -7);
  EXPECT_DOUBLE_EQ(exploit.of(-7), -7.0);
  // Explore ignores the task reward: 1.0 for the unvisited, 0 otherwise.
  EXPECT_DOUBLE_EQ(e.reward(1, 0, -7).of(-7), 1.0);
  EXPECT_DOUBLE_EQ(e.reward(1, 1, -7).of(-7), 0.0);
  EXPECT_DOUBLE_EQ(e.reward(1, 12, 20).of(20), 0.0);
}

TEST(TexploreEe, SwitchesToExploringExactlyBelowVmin) {
  const double v_min = -10;
  Ee e("{v_min: -10}");
  const std::vector<double> explore = {0.0, 0.3, 2.5};  // explore policy: action 2
  // The exploit policy's value is max_a Q_exploit(s, a), at action 1 here.
  EXPECT_EQ(e.act({-50, v_min, -30}, explore), 1u) << "V_exploit = V_min exploits";
  EXPECT_EQ(e.act({-50, std::nextafter(v_min, -1e9), -30}, explore), 2u) << "just below V_min explores";
  EXPECT_EQ(e.act({-50, -9.5, -30}, explore), 1u);
  for (uint64_t seed = 0; seed < 20; ++seed) EXPECT_EQ(e.act({-11, -12, -13}, explore, seed), 2u);
  // V_min 8 (Penalty Kick): a policy worth 7.99 explores.
  Ee kick("{v_min: 8}");
  EXPECT_EQ(kick.act({7.99, 0, 0}, explore), 2u);
  EXPECT_EQ(kick.act({8, 0, 0}, explore), 0u);
  // Without the objectives, choose() is the exploit policy.
  tx::Rng rng(1);
  const double s[2] = {0, 0}, q[3] = {-50, -40, -45};
  EXPECT_EQ(e.ref().choose(s, q, 3, rng), 1u);
}

TEST(TexploreEe, VisitLevelRisesOnlyWhenNothingAtItIsReachable) {
  Ee e("{v_min: 100}");  // always explores
  EXPECT_DOUBLE_EQ(e.reward(1, 1).intrinsic, 0.0);
  e.act({0, 0, 0}, {0.2, 0.0, 0.0});  // something unvisited reachable: the level stays
  EXPECT_DOUBLE_EQ(e.reward(1, 1).intrinsic, 0.0);
  e.act({0, 0, 0}, {0.0, 0.0, 0.0});  // nothing at level 0 reachable: once-visited next
  EXPECT_DOUBLE_EQ(e.reward(1, 1).intrinsic, 1.0);
  EXPECT_DOUBLE_EQ(e.reward(1, 0).intrinsic, 1.0);
  EXPECT_DOUBLE_EQ(e.reward(1, 2).intrinsic, 0.0);
  // A copy keeps the level; raising it in the copy leaves the original.
  tx::Object copy = e.object;
  Ee& orig = e;
  tx::Rng rng(2);
  std::vector<double> zeros(6, 0.0);
  const double s[2] = {0, 0};
  tx::ExplorerRef(copy).act(s, zeros.data(), 2, 3, rng);
  EXPECT_DOUBLE_EQ(orig.reward(1, 2).intrinsic, 0.0);
  Ee exploit_mode("{v_min: -100}");
  exploit_mode.act({0, 0, 0}, {0, 0, 0});  // exploiting: the level never moves
  EXPECT_DOUBLE_EQ(exploit_mode.reward(1, 1).intrinsic, 0.0);
}

TEST(TexploreEe, VminIsRequired) {
  try {
    Ee e("{explore_reward: 1}");
    ADD_FAILURE() << "created without v_min";
  } catch (const tx::Error& err) {
    const std::string what = err.what();
    EXPECT_EQ(err.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("v_min"), std::string::npos) << what;
    EXPECT_NE(what.find("agent.explorer"), std::string::npos) << what;
    EXPECT_NE(what.find("missing required"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(TexploreEeConformance, "texplore_ee", "{v_min: -10}", "taxi", "{}");
