// No Trap Room facts from docs/domains/no_trap_room.md (book Section 5.5).
#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {
constexpr uint32_t N = 0, E = 1, S = 2, W = 3;
}

TEST(NoTrapRoom, Spec) {
  Env e("no_trap_room");
  EXPECT_EQ(e.spec.name, "no_trap_room");
  ASSERT_EQ(e.spec.num_features(), 2u);
  EXPECT_EQ(e.spec.features[0].max, 6);
  EXPECT_EQ(e.spec.features[1].max, 8);
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"NORTH", "EAST", "SOUTH", "WEST"}));
  EXPECT_EQ(e.spec.reward_min, -1);
  EXPECT_EQ(e.spec.reward_max, 0);
  EXPECT_DOUBLE_EQ(e.spec.discount, 0.998);
  EXPECT_EQ(e.spec.max_steps, 1000u);
  EXPECT_EQ(e.seeds().size(), 1u);
}

TEST(NoTrapRoom, NoTrapsAnywhere) {
  Env e("no_trap_room", "{stochastic: false}");
  // Sweep every row west to east and back, never entering the goal column
  // from above at row 3 except at the end.
  for (int r = 0; r < 7; ++r) {
    e.reset(1);
    for (int k = 0; k < 8; ++k) ASSERT_EQ(e.step(E).reward, -1);  // row 0 -> (0,8)
    for (int k = 0; k < r; ++k) ASSERT_EQ(e.step(S).reward, -1);  // down column 8
    for (int k = 0; k < 8; ++k) {
      const tx::StepResult res = e.step(W);
      const bool goal = e.obs[0] == 3 && e.obs[1] == 4;
      ASSERT_EQ(res.reward, goal ? 0.0 : -1.0);
      ASSERT_EQ(res.terminated, goal);
      if (goal) break;
    }
  }
  // The former trap cells (2,4) and (5,3) pay -1.
  e.reset(2);
  for (int k = 0; k < 4; ++k) e.step(E);
  e.step(S);
  EXPECT_EQ(e.step(S).reward, -1);
  EXPECT_EQ(e.obs, (std::vector<double>{2, 4}));
  e.reset(3);
  for (int k = 0; k < 5; ++k) e.step(S);
  for (int k = 0; k < 2; ++k) e.step(E);
  EXPECT_EQ(e.step(E).reward, -1);
  EXPECT_EQ(e.obs, (std::vector<double>{5, 3}));
  (void)N;
}

TEST(NoTrapRoom, SlipFrequencies) {
  Env e("no_trap_room", "{max_steps: 200}");
  const auto st = txenv_test::move_stats(
      e, 0, 1, {{N, {-1, 0}}, {E, {0, 1}}, {S, {1, 0}}, {W, {0, -1}}}, 60000,
      [](int r, int c) { return r > 0 && r < 6 && c > 0 && c < 8; }, 22);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(0, 1), 0.1, 0.01);
  EXPECT_NEAR(st.p(0, -1), 0.1, 0.01);
}

TEST(NoTrapRoom, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic("no_trap_room", "{}", 9, 500);
  Env e("no_trap_room");
  txenv_test::expect_copy_continues_identically(e, 4, 37, 2000);
  txenv_test::expect_refused("no_trap_room", "{max_steps: 1.5}", "max_steps");
}

TEXPLORE_ENV_CONFORMANCE(NoTrapRoomConformance, "no_trap_room", "{}");
