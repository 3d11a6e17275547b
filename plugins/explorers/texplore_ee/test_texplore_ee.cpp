// The texplore_ee explorer through the real ABI: two objectives (exploit on
// the task reward, explore on 1.0 for the least-visited state-actions), the
// switch to exploring exactly below V_min (Alg. 6.1 line 6), the visit level
// as the minimum over the state-actions the agent knows, and V_min required.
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
    return reward_of(object, objective, visits, task);
  }
  static tx::PlanningReward reward_of(const tx::Object& o, uint32_t objective, double visits, double task = -1) {
    tx::ModelStats st;
    st.visits = visits;
    const double s[2] = {1, 1}, next[2] = {2, 1};
    return tx::ExplorerRef(o).objective_reward(objective, txexplorer_test::step_of(s, next, task, &st));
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
  // Reaching a least-visited state-action ends the simulated trajectory;
  // nothing else does.
  EXPECT_TRUE(e.reward(1, 0).ends);
  EXPECT_FALSE(e.reward(1, 1).ends);
  EXPECT_FALSE(e.reward(0, 0).ends);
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

TEST(TexploreEe, VisitLevelIsTheMinimumOverTheKnownStateActions) {
  Ee e("{v_min: 100}");  // always explores
  auto observe = [&](std::vector<double> s, uint32_t a, std::vector<double> next, bool terminal = false) {
    tx::Experience x;
    x.state = std::move(s);
    x.action = a;
    x.next_state = std::move(next);
    x.terminal = terminal;
    e.ref().observe(x);
  };
  auto level_is = [&](double level) {
    // 1.0 for visits <= L, 0 above.
    EXPECT_DOUBLE_EQ(e.reward(1, level).intrinsic, 1.0) << "L = " << level;
    EXPECT_DOUBLE_EQ(e.reward(1, level + 1).intrinsic, 0.0) << "L = " << level;
  };
  level_is(0);
  // Nothing reachable at level 0 does not raise it: only visits do.
  e.act({0, 0, 0}, {0.0, 0.0, 0.0});
  level_is(0);
  // Every action of state A once, and of B (reached) once: L = 1.
  const std::vector<double> a = {1, 1}, b = {2, 1}, c = {3, 1};
  for (uint32_t act = 0; act < 3; ++act) observe(a, act, b);
  level_is(0);  // B's actions are known and unvisited
  for (uint32_t act = 0; act < 2; ++act) observe(b, act, a);
  level_is(0);
  observe(b, 2, c, /*terminal=*/true);  // a terminal next state is not a state to act from
  level_is(1);
  // A second visit to everything but one state-action keeps L at 1.
  for (uint32_t act = 0; act < 3; ++act) observe(a, act, b);
  for (uint32_t act = 0; act < 2; ++act) observe(b, act, a);
  level_is(1);
  observe(b, 2, a);
  level_is(2);
  // A new state brings L back to 0; a copy keeps its counts and the original's stay.
  tx::Object copy = e.object;
  observe(c, 0, a);
  level_is(0);
  EXPECT_DOUBLE_EQ(Ee::reward_of(copy, 1, 2).intrinsic, 1.0);
  EXPECT_DOUBLE_EQ(Ee::reward_of(copy, 1, 3).intrinsic, 0.0);
  // Exploiting or exploring, act() never moves the level.
  Ee exploit_mode("{v_min: -100}");
  exploit_mode.act({0, 0, 0}, {0, 0, 0});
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
