// The bayesian_dp_like explorer through the real ABI: it asks for a member
// view of the model, keeps its member for a whole episode, draws it anew
// after every episode end uniformly over the members (fixed seeds, a
// 5-sigma bound), repeats per seed, and its copies draw independently.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../common/explorer_testing.hpp"

namespace {

struct Bdp {
  txexplorer_test::Crafted crafted;
  tx::Object object;
  explicit Bdp(uint64_t seed = 1) : object(crafted.explorer("bayesian_dp_like", "{}", seed)) {}
  tx::ExplorerRef ref() const { return tx::ExplorerRef(object); }
  std::vector<uint32_t> members(uint32_t m, int episodes) const {
    std::vector<uint32_t> out;
    for (int e = 0; e < episodes; ++e) {
      out.push_back(ref().view_member(m));
      ref().episode_end(-1.0);
    }
    return out;
  }
};

TEST(BayesianDpLike, AsksForAMemberViewOfTheModel) {
  Bdp b;
  ASSERT_NE(b.ref().model_view_ext(), nullptr);
  EXPECT_EQ(b.ref().view_kind(), uint32_t{TX_MODEL_VIEW_MEMBER});
}

TEST(BayesianDpLike, OneMemberForAWholeEpisode) {
  Bdp b;
  const uint32_t first = b.ref().view_member(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(b.ref().view_member(5), first);
  // The same draw, whatever the member count it is read for.
  EXPECT_EQ(b.ref().view_member(1), 0u);
}

TEST(BayesianDpLike, MembersAreUniformOverEpisodes) {
  constexpr uint32_t kMembers = 5;
  constexpr int kEpisodes = 20000;
  Bdp b(17);
  std::vector<int> counts(kMembers, 0);
  int changes = 0;
  uint32_t last = kMembers;
  for (uint32_t m : b.members(kMembers, kEpisodes)) {
    ASSERT_LT(m, kMembers);
    ++counts[m];
    changes += m != last;
    last = m;
  }
  const double p = 1.0 / kMembers, sd = std::sqrt(kEpisodes * p * (1 - p));
  for (uint32_t m = 0; m < kMembers; ++m) EXPECT_NEAR(counts[m], kEpisodes * p, 5 * sd) << "member " << m;
  // A new draw each episode: it changes with probability 1 - 1/m.
  const double q = 1 - p, sdc = std::sqrt(kEpisodes * q * p);
  EXPECT_NEAR(changes, kEpisodes * q, 5 * sdc);
}

TEST(BayesianDpLike, SameSeedSameMembersCopiesIndependent) {
  Bdp a(3), b(3), c(4);
  EXPECT_EQ(a.members(7, 50), b.members(7, 50));
  EXPECT_NE(Bdp(3).members(7, 50), c.members(7, 50));
  Bdp orig(5);
  const uint32_t before = orig.ref().view_member(1000);
  tx::Object copy = orig.object;
  EXPECT_EQ(tx::ExplorerRef(copy).view_member(1000), before);
  for (int i = 0; i < 10; ++i) tx::ExplorerRef(copy).episode_end(0);
  EXPECT_EQ(orig.ref().view_member(1000), before);
}

TEST(BayesianDpLike, ChoosesGreedily) {
  Bdp b;
  const double s[2] = {0, 0}, q[2] = {-2, -1};
  tx::Rng rng(1);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(b.ref().choose(s, q, 2, rng), 1u);
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(BayesianDpLikeConformance, "bayesian_dp_like", "{}", "two_rooms", "{}");
