// Behaviour of the epsilon_greedy explorer through the real ABI: action
// frequencies for a given epsilon, decay after each episode down to
// min_epsilon, the limits epsilon = 0 (greedy) and 1 (uniform), and the
// refusal of min_epsilon > epsilon. Frequencies are checked against the
// exact choice probabilities with fixed seeds and a 5-sigma binomial bound.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

constexpr uint32_t kActions = 4;
constexpr uint32_t kBest = 2;
const double kValues[kActions] = {0.5, -1.0, 3.0, 2.9};  // a unique argmax, kBest
const double kState[1] = {0};
constexpr int kDraws = 20000;

tx::EnvSpec four_action_spec() {
  tx::EnvSpec s;
  s.name = "four_actions";
  s.features = {{"x", 0, 3, true}};
  for (uint32_t a = 0; a < kActions; ++a) s.actions.push_back("a" + std::to_string(a));
  s.reward_min = -1;
  s.reward_max = 1;
  return s;
}

// The spec must outlive the explorer made for it.
struct Explorer {
  tx::EnvSpecMirror spec{four_action_spec()};
  tx::Object object;
  explicit Explorer(const std::string& yaml, uint64_t seed = 1) {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = seed;
    req.env = spec.c();
    req.instance_name = "explorer";
    object = texplore::conformance::runtime().create(TX_KIND_EXPLORER, "epsilon_greedy", req);
  }
  tx::ExplorerRef ref() const { return tx::ExplorerRef(object); }
  std::vector<int> counts(uint64_t stream_seed, const double* values = kValues) const {
    tx::Rng rng(stream_seed);
    std::vector<int> c(kActions, 0);
    for (int i = 0; i < kDraws; ++i) ++c[ref().choose(kState, values, kActions, rng)];
    return c;
  }
};

void expect_binomial(int count, int n, double p, const std::string& what) {
  const double sd = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(count, n * p, 5 * sd) << what << ": " << count << " of " << n << ", expected p = " << p;
}

// With probability epsilon a uniform action (which may be the best one),
// else the best: P(best) = 1 - eps + eps/n, P(other) = eps/n each.
void expect_epsilon(const std::vector<int>& counts, double eps, const std::string& what) {
  for (uint32_t a = 0; a < kActions; ++a) {
    const double p = a == kBest ? 1 - eps + eps / kActions : eps / kActions;
    expect_binomial(counts[a], kDraws, p, what + ", action " + std::to_string(a));
  }
}

TEST(EpsilonGreedy, FrequenciesMatchEpsilon) {
  for (double eps : {0.1, 0.3, 0.65}) {
    Explorer e("{epsilon: " + std::to_string(eps) + "}");
    expect_epsilon(e.counts(11), eps, "epsilon " + std::to_string(eps));
  }
}

TEST(EpsilonGreedy, DefaultEpsilonIsTheBooksTenth) {
  Explorer e("{}");
  expect_epsilon(e.counts(12), 0.1, "default");
}

TEST(EpsilonGreedy, ZeroIsGreedy) {
  Explorer e("{epsilon: 0}");
  const auto c = e.counts(13);
  EXPECT_EQ(c[kBest], kDraws);
  // Ties are still broken at random.
  const double tied[kActions] = {1, 5, 0, 5};
  const auto t = e.counts(14, tied);
  EXPECT_EQ(t[0] + t[2], 0);
  expect_binomial(t[1], kDraws, 0.5, "tie, action 1");
}

TEST(EpsilonGreedy, OneIsUniform) {
  Explorer e("{epsilon: 1}");
  const auto c = e.counts(15);
  for (uint32_t a = 0; a < kActions; ++a)
    expect_binomial(c[a], kDraws, 1.0 / kActions, "epsilon 1, action " + std::to_string(a));
}

// epsilon 0.8, decay 0.5, floor 0.1: 0.8, 0.4, 0.2, then 0.1 for good.
TEST(EpsilonGreedy, DecaysAfterEachEpisodeDownToMinEpsilon) {
  Explorer e("{epsilon: 0.8, decay: 0.5, min_epsilon: 0.1}");
  const std::vector<double> expected = {0.8, 0.4, 0.2, 0.1, 0.1};
  for (size_t episode = 0; episode < expected.size(); ++episode) {
    expect_epsilon(e.counts(20 + episode), expected[episode],
                   "after " + std::to_string(episode) + " episodes");
    e.ref().episode_end(1.0);
  }
  for (int i = 0; i < 500; ++i) e.ref().episode_end(-1.0);
  expect_epsilon(e.counts(30), 0.1, "after 505 episodes");
}

// Without a floor epsilon decays towards pure greedy choice.
TEST(EpsilonGreedy, DecaysToGreedyWithoutFloor) {
  Explorer e("{epsilon: 0.5, decay: 0.5}");
  for (int i = 0; i < 80; ++i) e.ref().episode_end(0.0);  // epsilon 0.5^81 < 1e-24
  EXPECT_EQ(e.counts(31)[kBest], kDraws);
}

TEST(EpsilonGreedy, NoDecayByDefault) {
  Explorer e("{epsilon: 0.3}");
  for (int i = 0; i < 1000; ++i) e.ref().episode_end(5.0);
  expect_epsilon(e.counts(32), 0.3, "after 1000 episodes with the default decay");
}

TEST(EpsilonGreedy, MinEpsilonAboveEpsilonRefused) {
  try {
    Explorer e("{epsilon: 0.1, min_epsilon: 0.2}");
    ADD_FAILURE() << "accepted min_epsilon 0.2 > epsilon 0.1";
  } catch (const tx::Error& err) {
    const std::string what = err.what();
    EXPECT_EQ(err.status(), TX_ERR_PARAMETER) << what;
    EXPECT_NE(what.find("min_epsilon"), std::string::npos) << what;
    EXPECT_NE(what.find("explorer"), std::string::npos) << "names no place: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  }
  // Equal is fine: a constant epsilon.
  Explorer equal("{epsilon: 0.2, decay: 0.5, min_epsilon: 0.2}");
  equal.ref().episode_end(0.0);
  expect_epsilon(equal.counts(33), 0.2, "min_epsilon = epsilon after one episode");
}

}  // namespace

TEXPLORE_EXPLORER_CONFORMANCE(EpsilonGreedyConformance, "epsilon_greedy", "{}", "two_rooms", "{}");
TEXPLORE_EXPLORER_CONFORMANCE(EpsilonGreedyDecayConformance, "epsilon_greedy",
                              "{epsilon: 0.4, decay: 0.9, min_epsilon: 0.05}", "taxi", "{}");
