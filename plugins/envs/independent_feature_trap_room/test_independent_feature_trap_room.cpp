// Independent Feature Trap Room facts from
// docs/domains/independent_feature_trap_room.md.
#include "../common/env_testing.hpp"

#include "texplore/conformance.hpp"

using txenv_test::Env;

namespace {
constexpr uint32_t N = 0, E = 1, S = 2, W = 3;
const char* kName = "independent_feature_trap_room";
}

TEST(IndependentFeatureTrapRoom, Spec) {
  Env e(kName);
  EXPECT_EQ(e.spec.features[0].max, 6);
  EXPECT_EQ(e.spec.features[1].max, 8);
  EXPECT_EQ(e.spec.actions, (std::vector<std::string>{"NORTH", "EAST", "SOUTH", "WEST"}));
  EXPECT_EQ(e.spec.reward_min, -250);
  EXPECT_EQ(e.spec.reward_max, 0);
  EXPECT_DOUBLE_EQ(e.spec.discount, 0.998);
  EXPECT_EQ(e.seeds().size(), 1u);
}

TEST(IndependentFeatureTrapRoom, SameTraps) {
  Env e(kName, "{stochastic: false}");
  e.reset(1);
  for (int i = 0; i < 4; ++i) e.step(E);
  e.step(S);
  EXPECT_EQ(e.step(S).reward, -250);
  EXPECT_EQ(e.obs, (std::vector<double>{2, 4}));
  const tx::StepResult r = e.step(S);
  EXPECT_EQ(r.reward, 0);
  EXPECT_TRUE(r.terminated);
  e.reset(2);
  for (int k = 0; k < 5; ++k) e.step(S);
  for (int k = 0; k < 2; ++k) e.step(E);
  EXPECT_EQ(e.step(E).reward, -250);
  EXPECT_EQ(e.obs, (std::vector<double>{5, 3}));
}

TEST(IndependentFeatureTrapRoom, DiagonalSlipFrequencies) {
  Env e(kName, "{max_steps: 200}");
  const auto st = txenv_test::move_stats(
      e, 0, 1, {{N, {-1, 0}}, {E, {0, 1}}, {S, {1, 0}}, {W, {0, -1}}}, 60000,
      [](int r, int c) { return r > 0 && r < 6 && c > 0 && c < 8; }, 23);
  ASSERT_GE(st.n, 20000);
  EXPECT_NEAR(st.p(1, 0), 0.8, 0.01);
  EXPECT_NEAR(st.p(1, 1), 0.1, 0.01);   // diagonal to one side
  EXPECT_NEAR(st.p(1, -1), 0.1, 0.01);  // diagonal to the other
  EXPECT_EQ(st.p(0, 1) + st.p(0, -1), 0.0);  // never a pure perpendicular move
}

TEST(IndependentFeatureTrapRoom, BoundaryClipsEachCoordinate) {
  // Moving EAST along row 0: a slip north is clipped, leaving the intended
  // move; the intended axis always advances.
  Env e(kName, "{max_steps: 0}");
  long stayed = 0, moved_east = 0;
  for (uint64_t s = 0; s < 3000; ++s) {
    e.reset(s);
    e.step(E);
    if (e.obs[1] == 1) ++moved_east;
    if (e.obs[0] == 0) ++stayed;
  }
  EXPECT_EQ(moved_east, 3000);
  EXPECT_NEAR(stayed / 3000.0, 0.9, 0.02);  // 0.8 + the clipped 0.1
}

TEST(IndependentFeatureTrapRoom, SeedingAndCopies) {
  txenv_test::expect_reset_deterministic(kName, "{}", 9, 500);
  Env e(kName);
  txenv_test::expect_copy_continues_identically(e, 4, 37, 2000);
  txenv_test::expect_refused(kName, "{seeds: 2}", "seeds");
  (void)W;
}

TEXPLORE_ENV_CONFORMANCE(IndependentFeatureTrapRoomConformance, "independent_feature_trap_room", "{}");
