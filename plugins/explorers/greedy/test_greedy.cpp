// Behaviour of the greedy explorer through the real ABI: it always picks an
// argmax of the action values, breaks ties uniformly at random, ignores
// episode feedback, and offers no planning bonus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kActions = 5;

tx::EnvSpec five_action_spec() {
  tx::EnvSpec s;
  s.name = "five_actions";
  s.features = {{"x", 0, 3, true}};
  for (uint32_t a = 0; a < kActions; ++a) s.actions.push_back("a" + std::to_string(a));
  s.reward_min = -1;
  s.reward_max = 1;
  return s;
}

// The spec must outlive the explorer made for it.
struct Greedy {
  tx::EnvSpecMirror spec{five_action_spec()};
  tx::Object object;
  explicit Greedy(uint64_t seed = 1) {
    texplore::CreateRequest req;
    req.params_yaml = "{}";
    req.seed = seed;
    req.env = spec.c();
    object = texplore::conformance::runtime().create(TX_KIND_EXPLORER, "greedy", req);
  }
  tx::ExplorerRef ref() const { return tx::ExplorerRef(object); }
};

const double kState[1] = {0};

// |count - n p| within 5 standard deviations of a Binomial(n, p).
void expect_binomial(int count, int n, double p, const std::string& what) {
  const double sd = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(count, n * p, 5 * sd) << what << ": " << count << " of " << n << ", expected p = " << p;
}

TEST(Greedy, AlwaysChoosesTheArgmax) {
  Greedy g;
  tx::Rng values_rng(4), rng(5);
  for (int i = 0; i < 5000; ++i) {
    std::vector<double> v(kActions);
    for (auto& x : v) x = values_rng.normal(0.0, 3.0);
    const uint32_t best = static_cast<uint32_t>(std::max_element(v.begin(), v.end()) - v.begin());
    ASSERT_EQ(g.ref().choose(kState, v.data(), kActions, rng), best) << "draw " << i;
  }
  // Margins far below the values' scale still decide.
  const double close[kActions] = {1e9, 1e9 + 1, 1e9 - 1, -1e9, 1e9 + 0.5};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(g.ref().choose(kState, close, kActions, rng), 1u);
  const double tiny[kActions] = {-1e-300, -2e-300, 0.0, -1e-310, -1.0};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(g.ref().choose(kState, tiny, kActions, rng), 2u);
}

// Each tied best action is chosen, about equally often; the others never.
TEST(Greedy, BreaksTiesUniformlyAtRandom) {
  Greedy g;
  tx::Rng rng(17);
  const double values[kActions] = {1, 3, 3, 0, 3};
  const int n = 6000;
  std::vector<int> counts(kActions, 0);
  for (int i = 0; i < n; ++i) ++counts[g.ref().choose(kState, values, kActions, rng)];
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[3], 0);
  for (uint32_t a : {1u, 2u, 4u}) expect_binomial(counts[a], n, 1.0 / 3, "tied action " + std::to_string(a));

  const double all_equal[kActions] = {-2, -2, -2, -2, -2};
  std::fill(counts.begin(), counts.end(), 0);
  for (int i = 0; i < n; ++i) ++counts[g.ref().choose(kState, all_equal, kActions, rng)];
  for (uint32_t a = 0; a < kActions; ++a)
    expect_binomial(counts[a], n, 1.0 / kActions, "all equal, action " + std::to_string(a));
}

// The choice is drawn from the stream the caller passes, not a private one.
TEST(Greedy, TieBreakingFollowsTheCallersStream) {
  Greedy a(1), b(99);
  const double values[kActions] = {2, 2, 2, 2, 2};
  std::vector<uint32_t> from_a, from_b, other_stream;
  tx::Rng ra(8), rb(8), rc(9);
  for (int i = 0; i < 200; ++i) {
    from_a.push_back(a.ref().choose(kState, values, kActions, ra));
    from_b.push_back(b.ref().choose(kState, values, kActions, rb));
    other_stream.push_back(a.ref().choose(kState, values, kActions, rc));
  }
  EXPECT_EQ(from_a, from_b) << "the explorer's own seed changed its choices";
  EXPECT_NE(from_a, other_stream) << "200 five-way ties broke the same way on two different streams";
}

TEST(Greedy, EpisodeFeedbackChangesNothing) {
  Greedy g;
  const double values[kActions] = {0, 4, 4, 1, 4};
  auto choices = [&] {
    tx::Rng rng(3);
    std::vector<uint32_t> out;
    for (int i = 0; i < 300; ++i) out.push_back(g.ref().choose(kState, values, kActions, rng));
    return out;
  };
  const auto before = choices();
  for (int i = 0; i < 100; ++i) g.ref().episode_end(i % 2 ? 50.0 : -50.0);
  EXPECT_EQ(choices(), before);
}

// Greedy adds nothing to the planner's backups: the capability is absent
// (a NULL planning_bonus, abi.h 1.1), and the SDK view reads that as no bonus.
TEST(Greedy, OffersNoPlanningBonus) {
  Greedy g;
  const tx_object* o = g.object.c();
  const auto* vt = static_cast<const tx_explorer_vtable*>(o->vtable);
  EXPECT_EQ(vt->planning_bonus, nullptr);
  EXPECT_FALSE(g.ref().has_bonus());
  for (double novelty : {0.0, 1.0}) EXPECT_EQ(g.ref().planning_bonus({5, 2.0, 0.5, novelty, 0.0}), 0.0);
}

TEST(Greedy, HasNoParameters) {
  const texplore::PluginInfo* info = texplore::conformance::require_plugin(TX_KIND_EXPLORER, "greedy");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->params.empty());
}

}  // namespace

// Greedy has no parameters; the second suite runs it on another action count.
TEXPLORE_EXPLORER_CONFORMANCE(GreedyConformance, "greedy", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(GreedyTaxiConformance, "greedy", "{}", "taxi", "{}");
