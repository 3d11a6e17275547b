// Behaviour of dirichlet_model through the real ABI: the posterior
// predictive equals the Dirichlet's mean by hand, an untried state-action
// jumps uniformly to a known cell with the optimistic reward, members are
// fixed posterior draws that average to the posterior mean, BOSS's B
// resamples them all, and a continuous feature needs a discretization.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

// x in {0, 1, 2, 3}, two actions, rewards in [-1, 2].
tx::EnvSpec integer_spec() {
  tx::EnvSpec s;
  s.name = "small";
  s.features = {{"x", 0, 3, true}};
  s.actions = {"a0", "a1"};
  s.reward_min = -1;
  s.reward_max = 2;
  s.discount = 0.9;
  return s;
}

tx::Experience step(double s, uint32_t a, double next, double r, bool terminal = false) {
  tx::Experience e;
  e.state = {s};
  e.action = a;
  e.next_state = {next};
  e.reward = r;
  e.terminal = terminal;
  return e;
}

struct Model {
  tx::EnvSpecMirror spec;
  tx::Object object;
  explicit Model(const std::string& yaml, const tx::EnvSpec& s = integer_spec()) : spec(s) {
    texplore::CreateRequest req;
    req.params_yaml = yaml;
    req.seed = 3;
    req.env = spec.c();
    req.instance_name = "model";
    object = texplore::conformance::runtime().create(TX_KIND_MODEL, "dirichlet_model", req);
  }
  tx::ModelRef ref() const { return tx::ModelRef(object); }
  void train(const tx::Experience& x, int times = 1) const {
    for (int i = 0; i < times; ++i) ref().update({x});
  }
};

// From x = 0 with a0: three times to 1, once to 2 (rewards -1); x = 3 is
// never seen, so the support is {0, 1, 2}.
void train_example(const Model& m) {
  m.train(step(0, 0, 1, -1), 3);
  m.train(step(0, 0, 2, -1));
}

struct Outcome {
  double p, reward;
  bool terminal;
  double next;
};

std::vector<Outcome> outcomes(const Model& m, double s, uint32_t a) {
  std::vector<double> buf;
  uint32_t count = 0;
  EXPECT_TRUE(m.ref().distribution(&s, nullptr, 0, a, 1, buf, count));
  std::vector<Outcome> out;
  for (uint32_t o = 0; o < count; ++o) out.push_back({buf[o * 4], buf[o * 4 + 1], buf[o * 4 + 2] > 0.5, buf[o * 4 + 3]});
  std::sort(out.begin(), out.end(), [](const Outcome& a, const Outcome& b) { return a.next < b.next; });
  return out;
}

// Dirichlet(3 + 1, 1 + 1; novel 1): P(1) = 4/7, P(2) = 2/7, and the novel
// 1/7 on the one known cell not seen from here (x = 0). Reward: (2 - 4) / 5.
TEST(DirichletModel, PosteriorPredictiveIsTheDirichletMean) {
  const Model m("{}");
  train_example(m);
  const auto d = outcomes(m, 0, 0);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].next, 0);
  EXPECT_NEAR(d[0].p, 1.0 / 7, 1e-12);
  EXPECT_EQ(d[1].next, 1);
  EXPECT_NEAR(d[1].p, 4.0 / 7, 1e-12);
  EXPECT_EQ(d[2].next, 2);
  EXPECT_NEAR(d[2].p, 2.0 / 7, 1e-12);
  for (const auto& o : d) {
    EXPECT_NEAR(o.reward, -0.4, 1e-12);
    EXPECT_FALSE(o.terminal);
  }
  // sample() draws from the same distribution.
  tx::Rng rng(1);
  int ones = 0;
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    double s = 0, next = 0, r = 0;
    bool t = false;
    ASSERT_TRUE(m.ref().sample(&s, nullptr, 0, 0, rng, &next, r, t));
    ones += next == 1 ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(ones) / n, 4.0 / 7, 0.01);
}

TEST(DirichletModel, UntriedStateActionJumpsUniformlyToAKnownCellWithTheOptimisticReward) {
  const Model m("{}");
  train_example(m);
  const auto d = outcomes(m, 0, 1);
  ASSERT_EQ(d.size(), 3u);
  for (const auto& o : d) {
    EXPECT_NEAR(o.p, 1.0 / 3, 1e-12);
    EXPECT_EQ(o.reward, 2.0);
  }
  // Nothing learnt yet: unknown.
  const Model fresh("{}");
  double s = 0, next = 0, r = 0;
  bool t = false;
  tx::Rng rng(1);
  EXPECT_FALSE(fresh.ref().sample(&s, nullptr, 0, 0, rng, &next, r, t));
}

// 400 next states drawn from member `member` at (0, a0) with a fixed stream.
std::vector<double> draws(const Model& m, uint32_t member, uint64_t stream = 9) {
  tx::Rng rng(stream);
  std::vector<double> v;
  for (int i = 0; i < 400; ++i) {
    double s = 0, next = 0, r = 0;
    bool t = false;
    EXPECT_TRUE(m.ref().sample_member(member, &s, nullptr, 0, 0, rng, &next, r, t));
    v.push_back(next);
  }
  return v;
}
double share_of(const std::vector<double>& v, double x) {
  return static_cast<double>(std::count(v.begin(), v.end(), x)) / static_cast<double>(v.size());
}

// A member is one model drawn from the posterior: asked again it answers
// the same; members differ; over many members the chance of x = 1 averages
// to the posterior mean 4/7.
TEST(DirichletModel, MembersAreFixedPosteriorDrawsThatAverageToTheMean) {
  const Model m("{members: 300}");
  train_example(m);
  EXPECT_EQ(m.ref().num_members(), 300u);
  EXPECT_EQ(draws(m, 0), draws(m, 0));
  EXPECT_NE(draws(m, 0), draws(m, 1));
  double mean = 0;
  std::vector<double> shares;
  for (uint32_t j = 0; j < 300; ++j) {
    shares.push_back(share_of(draws(m, j, 100 + j), 1));
    mean += shares.back() / 300;
  }
  EXPECT_NEAR(mean, 4.0 / 7, 0.02);
  // The members' chances spread as a Beta(4, 3) does (sd 0.175), plus the
  // sampling noise of 400 draws: clearly more than the noise alone (0.025).
  double var = 0;
  for (double x : shares) var += (x - mean) * (x - mean) / 299;
  EXPECT_GT(std::sqrt(var), 0.12);
  EXPECT_LT(std::sqrt(var), 0.23);
}

// resample_visits 0: a state-action's draws change when its counts do.
// B = 6 (BOSS): every member keeps its draws until some state-action
// reaches 6 visits, then all are drawn again.
TEST(DirichletModel, BossResamplesEveryMemberWhenAStateActionReachesB) {
  const Model each("{members: 2}");
  train_example(each);
  const auto before = draws(each, 0);
  each.train(step(0, 0, 1, -1));
  EXPECT_NE(draws(each, 0), before);

  const Model boss("{members: 2, resample_visits: 6}");
  train_example(boss);  // 4 visits of (0, a0): no resampling yet, the members see nothing tried
  boss.train(step(3, 1, 3, 0));  // x = 3 joins the support
  const auto first = draws(boss, 0);
  EXPECT_EQ(share_of(first, 1) + share_of(first, 2) + share_of(first, 0) + share_of(first, 3), 1.0);
  boss.train(step(0, 0, 1, -1));  // 5 visits
  EXPECT_EQ(draws(boss, 0), first) << "the sampled models stay fixed until a state-action reaches B";
  boss.train(step(0, 0, 1, -1));  // 6: every member is drawn again, from the 6 visits
  const auto sixth = draws(boss, 0);
  EXPECT_NE(sixth, first);
  EXPECT_GT(share_of(sixth, 1), 0.2) << "x = 1 was seen 5 times in 6";
  boss.train(step(0, 0, 2, -1));  // 7: kept again
  EXPECT_EQ(draws(boss, 0), sixth);
}

TEST(DirichletModel, AContinuousFeatureNeedsADiscretization) {
  tx::EnvSpec s = integer_spec();
  s.features = {{"y", 0, 1, false}};
  try {
    Model m("{}", s);
    FAIL() << "a continuous feature without nbins was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nbins"), std::string::npos) << what;
    EXPECT_NE(what.find("discretized"), std::string::npos) << what;
  }
  Model ok("{nbins: [4]}", s);
  ok.train(step(0.1, 0, 0.9, 1));
  const double y = 0.1;
  double next = 0, r = 0;
  bool t = false;
  tx::Rng rng(2);
  EXPECT_TRUE(ok.ref().sample(&y, nullptr, 0, 0, rng, &next, r, t));
  EXPECT_TRUE(next == 0.1 || next == 0.9) << next;  // a cell's mean state
}

}  // namespace

TEXPLORE_MODEL_CONFORMANCE(DirichletModelConformance, "dirichlet_model", "{}", "two_rooms", "{}", 0);
TEXPLORE_MODEL_CONFORMANCE(DirichletModelBossConformance, "dirichlet_model", "{members: 3, resample_visits: 2}",
                           "two_rooms", "{}", 1);
