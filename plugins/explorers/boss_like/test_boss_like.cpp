// The boss_like explorer through the real ABI: it asks for the optimistic
// view of the model and chooses greedily on the merged values. The host's
// side (planners over members x actions, Eq. 10's max) is tested in
// test/core/test_exploration.cpp.
#include <gtest/gtest.h>

#include <string>

#include "../common/explorer_testing.hpp"

namespace {

TEST(BossLike, AsksForTheOptimisticViewAndChoosesGreedily) {
  const txexplorer_test::Crafted crafted(txexplorer_test::grid_spec({"left", "right", "stay"}));
  tx::Object o = crafted.explorer("boss_like");
  const tx::ExplorerRef e(o);
  ASSERT_NE(e.model_view_ext(), nullptr);
  EXPECT_EQ(e.view_kind(), uint32_t{TX_MODEL_VIEW_OPTIMISTIC});
  EXPECT_EQ(e.planning_reward_ext(), nullptr);
  EXPECT_EQ(e.objectives_ext(), nullptr);
  const double s[2] = {0, 0}, q[3] = {-2, 5, -1};
  tx::Rng rng(1);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(e.choose(s, q, 3, rng), 1u);
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(BossLikeConformance, "boss_like", "{}", "two_rooms", "{}");
