// Behaviour of texplore_model through the real ABI: relative prediction in
// unseen states, k-action history inputs, synchronic arcs (Eqs. 6-8),
// statistics (Eqs. 19, 21), the aggregate distribution (Eq. 16), copies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

tx::EnvSpec make_spec(const std::vector<tx::Feature>& features, uint32_t actions,
                      double rmin = -1, double rmax = 0) {
  tx::EnvSpec s;
  s.name = "crafted";
  s.features = features;
  for (uint32_t a = 0; a < actions; ++a) s.actions.push_back("a" + std::to_string(a));
  s.reward_min = rmin;
  s.reward_max = rmax;
  s.discount = 0.9;
  return s;
}

class ModelTest : public ::testing::Test {
 protected:
  bool have(const char* name) { return rt_.find(name) != nullptr; }

  tx::Object make_model(const tx::EnvSpec& spec, const std::string& params, uint32_t k = 0,
                        uint64_t seed = 1) {
    mirror_ = std::make_unique<tx::EnvSpecMirror>(spec);
    texplore::CreateRequest req;
    req.params_yaml = params;
    req.seed = seed;
    req.env = mirror_->c();
    req.history_length = k;
    req.instance_name = "agent.model";
    return rt_.create(TX_KIND_MODEL, "texplore_model", req);
  }

  texplore::Runtime rt_;
  std::unique_ptr<tx::EnvSpecMirror> mirror_;
};

#define REQUIRE_LEARNER(name) \
  if (!have(name)) GTEST_SKIP() << "learner plugin '" << name << "' not built yet"

tx::Experience exp1(std::vector<double> s, std::vector<uint32_t> h, uint32_t a,
                    std::vector<double> next, double r = -1, bool term = false) {
  tx::Experience e;
  e.state = std::move(s);
  e.history = std::move(h);
  e.action = a;
  e.next_state = std::move(next);
  e.reward = r;
  e.terminal = term;
  return e;
}

TEST_F(ModelTest, UnknownBeforeAnyUpdate) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 2);
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  tx::ModelRef M(m);
  tx::Rng rng(3);
  double s[1] = {4}, next[1] = {-7};
  double r = 0;
  bool t = false;
  EXPECT_FALSE(M.sample(s, nullptr, 0, 0, rng, next, r, t));
  EXPECT_EQ(next[0], -7);  // nothing written for an unknown prediction
}

// A NaN from the environment used to fail inside a learner ("output of
// example 0 is not finite"), blaming it; the model names the env instead.
TEST_F(ModelTest, ANonFiniteExperienceIsBlamedOnTheEnvNotALearner) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}, {"y", 0, 10, true}}, 2);
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  auto error = [&](const tx::Experience& x) {
    try {
      tx::ModelRef(m).update({exp1({1, 1}, {}, 0, {2, 1}), x});
    } catch (const tx::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error(exp1({1, 1}, {}, 1, {2, NAN})).find(
                "agent.model: update: experience 1 (from env 'crafted') has a non-finite next_state[1] ('y') = nan"),
            std::string::npos);
  EXPECT_NE(error(exp1({1, 1}, {}, 1, {2, 1}, INFINITY)).find("experience 1 (from env 'crafted') has a non-finite "
                                                                 "reward = inf"),
            std::string::npos);
  EXPECT_EQ(error(exp1({1, 1}, {}, 1, {2, NAN})).find("learner"), std::string::npos);
}

// Predictions are checked where the model reads them (a malformed one fails
// the trial naming the learner: test/experiments/test_safety.cpp); a real
// learner's distributions pass those checks.
TEST_F(ModelTest, WellFormedLearnerPredictionsPassTheChecks) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 2);
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  tx::ModelRef(m).update({exp1({1}, {}, 0, {2})});
  // A well-formed forest of one c45 tree passes.
  std::vector<double> buf;
  uint32_t count = 0;
  double s[1] = {1};
  EXPECT_TRUE(tx::ModelRef(m).distribution(s, nullptr, 0, 0, 1, buf, count));
  EXPECT_GT(count, 0u);
}

// Section 4.1: each action adds a constant; trained only in [0, 50]^2 the
// relative model predicts s + delta in [60, 90]^2. The absolute model cannot.
// A single C4.5 tree is exact; the book's forest (members drop inputs from
// their split candidates, so a member may keep a mixed leaf) nearly so.
TEST_F(ModelTest, RelativePredictionGeneralisesToUnseenStates) {
  REQUIRE_LEARNER("random_forest");
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 100, true}, {"y", 0, 100, true}}, 2);
  const double dx[2] = {1, 0}, dy[2] = {0, 2};
  std::vector<tx::Experience> data;
  tx::Rng gen(11);
  for (int i = 0; i < 200; ++i) {
    const double x = static_cast<double>(gen.uniform_int(0, 50));
    const double y = static_cast<double>(gen.uniform_int(0, 50));
    const uint32_t a = gen.index(2);
    data.push_back(exp1({x, y}, {}, a, {x + dx[a], y + dy[a]}));
  }
  auto accuracy = [&](const std::string& params) {
    tx::Object m = make_model(spec, params);
    tx::ModelRef(m).update(data);
    tx::Rng rng(5), queries(17);
    int ok = 0;
    const int total = 200;
    for (int i = 0; i < total; ++i) {
      const double s[2] = {static_cast<double>(queries.uniform_int(60, 90)),
                           static_cast<double>(queries.uniform_int(60, 90))};
      const uint32_t a = queries.index(2);
      double next[2] = {}, r = 0;
      bool t = false;
      EXPECT_TRUE(tx::ModelRef(m).sample(s, nullptr, 0, a, rng, next, r, t));
      ok += next[0] == s[0] + dx[a] && next[1] == s[1] + dy[a];
      EXPECT_EQ(r, -1);
      EXPECT_FALSE(t);
    }
    return static_cast<double>(ok) / total;
  };
  EXPECT_EQ(accuracy("{learner: c45_tree}"), 1.0);
  EXPECT_GT(accuracy("{learner: random_forest}"), 0.85);
  // Absolute outputs stay within the training range [0, 52].
  EXPECT_EQ(accuracy("{learner: c45_tree, relative: false}"), 0.0);
  EXPECT_EQ(accuracy("{learner: random_forest, relative: false}"), 0.0);
}

// Section 4.1.2 on Delayed-Gridworld-like data: the executed move is the
// action taken two steps earlier. With k = 2 the model predicts it; with
// k = 0 it cannot tell the cases apart.
TEST_F(ModelTest, HistoryInputsMakeDelayedDomainPredictable) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 1000, true}}, 2);
  auto run = [&](uint32_t k) {
    std::vector<tx::Experience> data;
    tx::Rng gen(21);
    double x = 500;
    std::vector<uint32_t> past;  // most recent first
    for (int t = 0; t < 400; ++t) {
      const uint32_t a = gen.index(2);
      const double move = past.size() >= 2 ? (past[1] == 1 ? 1.0 : -1.0) : 0.0;
      std::vector<uint32_t> h(past.begin(), past.begin() + std::min<size_t>(k, past.size()));
      data.push_back(exp1({x}, h, a, {x + move}));
      x += move;
      past.insert(past.begin(), a);
      if (past.size() > 2) past.pop_back();
    }
    tx::Object m = make_model(spec, "{learner: c45_tree}", k);
    tx::ModelRef(m).update(data);
    tx::Rng rng(9);
    int ok = 0, total = 0;
    for (uint32_t a = 0; a < 2; ++a)
      for (uint32_t h1 = 0; h1 < 2; ++h1)
        for (uint32_t h2 = 0; h2 < 2; ++h2)
          for (int rep = 0; rep < 25; ++rep) {
            const double s[1] = {static_cast<double>(400 + 7 * rep)};
            const uint32_t hist[2] = {h1, h2};
            double next[1] = {}, r = 0;
            bool term;
            EXPECT_TRUE(tx::ModelRef(m).sample(s, hist, k, a, rng, next, r, term));
            ok += next[0] == s[0] + (h2 == 1 ? 1.0 : -1.0);
            ++total;
          }
    return static_cast<double>(ok) / total;
  };
  EXPECT_EQ(run(2), 1.0);
  EXPECT_LT(run(0), 0.8);
}

// A history shorter than k (start of life) is padded with the 'no action'
// symbol; the model learns what happens then separately.
TEST_F(ModelTest, ShortHistoryUsesNoActionSymbol) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 100, true}}, 2);
  std::vector<tx::Experience> data;
  for (int i = 0; i < 20; ++i) {
    const double x = 10 + i;
    data.push_back(exp1({x}, {}, 0, {x}));                // no past action: no move
    data.push_back(exp1({x}, {0}, 0, {x + 1}));           // past action 0: +1
    data.push_back(exp1({x}, {1}, 0, {x + 3}));           // past action 1: +3
  }
  tx::Object m = make_model(spec, "{learner: c45_tree}", 1);
  tx::Rng rng(2);
  tx::ModelRef(m).update(data);
  const double s[1] = {50};
  const uint32_t h0[1] = {0}, h1[1] = {1};
  double next[1] = {}, r = 0;
  bool t = false;
  ASSERT_TRUE(tx::ModelRef(m).sample(s, nullptr, 0, 0, rng, next, r, t));
  EXPECT_EQ(next[0], 50);
  ASSERT_TRUE(tx::ModelRef(m).sample(s, h0, 1, 0, rng, next, r, t));
  EXPECT_EQ(next[0], 51);
  ASSERT_TRUE(tx::ModelRef(m).sample(s, h1, 1, 0, rng, next, r, t));
  EXPECT_EQ(next[0], 53);
}

// Section 4.1.3: s'_1 - s_1 equals s'_0 - s_0, drawn at random. With
// synchronic arcs the sampled pair is consistent (Eq. 8); without, the
// features are drawn independently (Eq. 9).
TEST_F(ModelTest, SynchronicArcsCoupleDependentFeatures) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x0", 0, 100, true}, {"x1", 0, 100, true}}, 1);
  std::vector<tx::Experience> data;
  tx::Rng gen(31);
  for (int i = 0; i < 300; ++i) {
    const double x0 = 50, x1 = 50;  // one state: the change is pure noise there
    const double d = gen.bernoulli(0.5) ? 1.0 : -1.0;
    data.push_back(exp1({x0, x1}, {}, 0, {x0 + d, x1 + d}));
  }
  auto consistency = [&](bool arcs, std::vector<double>* dist) {
    tx::Object m = make_model(spec, std::string("{learner: c45_tree, synchronic_arcs: ") +
                                        (arcs ? "true" : "false") + "}");
    tx::ModelRef M(m);
    M.update(data);
    tx::Rng rng(4);
    int same = 0;
    const int N = 400;
    const double s[2] = {50, 50};
    for (int i = 0; i < N; ++i) {
      double next[2] = {}, r = 0;
      bool t = false;
      EXPECT_TRUE(M.sample(s, nullptr, 0, 0, rng, next, r, t));
      same += (next[0] - s[0]) == (next[1] - s[1]);
    }
    uint32_t count = 0;
    EXPECT_TRUE(M.distribution(s, nullptr, 0, 0, 2, *dist, count));
    dist->resize(static_cast<size_t>(count) * 5);
    return static_cast<double>(same) / N;
  };
  std::vector<double> with, without;
  EXPECT_EQ(consistency(true, &with), 1.0);
  const double indep = consistency(false, &without);
  EXPECT_GT(indep, 0.35);
  EXPECT_LT(indep, 0.65);
  // Eq. 8 vs Eq. 9: two joint outcomes with arcs, four without.
  EXPECT_EQ(with.size() / 5, 2u);
  EXPECT_EQ(without.size() / 5, 4u);
  double total = 0;
  for (size_t o = 0; o < with.size(); o += 5) {
    EXPECT_EQ(with[o + 3] - 50, with[o + 4] - 50);
    total += with[o];
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST_F(ModelTest, DistributionIsTheAggregateProduct) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 1, -1, 5);
  std::vector<tx::Experience> data;
  // 3 of 4 experiences move +1, one moves -1; reward 2 or 4; never terminal.
  data.push_back(exp1({5}, {}, 0, {6}, 2));
  data.push_back(exp1({5}, {}, 0, {6}, 4));
  data.push_back(exp1({5}, {}, 0, {6}, 2));
  data.push_back(exp1({5}, {}, 0, {4}, 4));
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  tx::ModelRef(m).update(data);
  std::vector<double> buf;
  uint32_t count = 0;
  const double s[1] = {5};
  ASSERT_TRUE(tx::ModelRef(m).distribution(s, nullptr, 0, 0, 1, buf, count));
  ASSERT_EQ(count, 2u);
  std::map<double, double> p;
  for (uint32_t o = 0; o < count; ++o) {
    p[buf[o * 4 + 3]] += buf[o * 4];
    EXPECT_NEAR(buf[o * 4 + 1], 3.0, 1e-9);  // expected reward
    EXPECT_EQ(buf[o * 4 + 2], 0.0);
  }
  EXPECT_NEAR(p[6], 0.75, 1e-9);
  EXPECT_NEAR(p[4], 0.25, 1e-9);
}

// A trap's penalty belongs to the cell entered: with reward_inputs:
// transition the sampled reward follows the sampled move (and the
// distribution's expected reward is per outcome); with state_action it is
// drawn apart from the move, so a move into the trap can come with -1.
TEST_F(ModelTest, TransitionRewardFollowsThePredictedMove) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 1, -250, 0);
  std::vector<tx::Experience> data;
  for (int i = 0; i < 6; ++i) {
    data.push_back(exp1({5}, {}, 0, {6}, -250));  // into the trap at 6
    data.push_back(exp1({5}, {}, 0, {4}, -1));
  }
  const double s[1] = {5};
  auto mismatched_draws = [&](const std::string& inputs) {
    tx::Object m = make_model(spec, "{learner: c45_tree, reward_inputs: " + inputs + "}");
    tx::ModelRef M(m);
    M.update(data);
    tx::Rng rng(8);
    int mismatched = 0;
    for (int i = 0; i < 400; ++i) {
      double next[1] = {}, r = 0;
      bool t = false;
      EXPECT_TRUE(M.sample(s, nullptr, 0, 0, rng, next, r, t));
      EXPECT_TRUE(r == -250 || r == -1) << r;
      mismatched += (next[0] == 6) != (r == -250);
    }
    std::vector<double> buf;
    uint32_t count = 0;
    EXPECT_TRUE(M.distribution(s, nullptr, 0, 0, 1, buf, count));
    EXPECT_EQ(count, 2u);
    for (uint32_t o = 0; o < count; ++o) {
      const double expected = inputs == "transition" ? (buf[o * 4 + 3] == 6 ? -250.0 : -1.0) : -125.5;
      EXPECT_NEAR(buf[o * 4 + 1], expected, 1e-9) << inputs << " outcome x' = " << buf[o * 4 + 3];
    }
    return mismatched;
  };
  EXPECT_EQ(mismatched_draws("transition"), 0);
  EXPECT_GT(mismatched_draws("state_action"), 100);  // about half of 400
}

TEST_F(ModelTest, ClipToBounds) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, false}}, 1);
  std::vector<tx::Experience> data;
  for (int i = 0; i < 10; ++i) data.push_back(exp1({1.0 * i}, {}, 0, {i + 3.0}));
  tx::Object clip = make_model(spec, "{learner: c45_tree}");
  tx::Object free = make_model(spec, "{learner: c45_tree, clip_to_bounds: false}");
  tx::ModelRef(clip).update(data);
  tx::ModelRef(free).update(data);
  tx::Rng rng(1);
  const double s[1] = {9.5};
  double next[1] = {}, r = 0;
  bool t = false;
  ASSERT_TRUE(tx::ModelRef(clip).sample(s, nullptr, 0, 0, rng, next, r, t));
  EXPECT_EQ(next[0], 10.0);
  ASSERT_TRUE(tx::ModelRef(free).sample(s, nullptr, 0, 0, rng, next, r, t));
  EXPECT_EQ(next[0], 12.5);
}

TEST_F(ModelTest, TerminalLearned) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 2);
  std::vector<tx::Experience> data;
  for (int i = 0; i < 10; ++i) {
    data.push_back(exp1({1.0 * i}, {}, 0, {1.0 * i}, -1, false));
    data.push_back(exp1({1.0 * i}, {}, 1, {1.0 * i}, 0, true));
  }
  for (const char* mode : {"sample", "threshold"}) {
    tx::Object m = make_model(spec, std::string("{learner: c45_tree, terminal_mode: ") + mode + "}");
    tx::ModelRef(m).update(data);
    tx::Rng rng(1);
    const double s[1] = {3};
    double next[1] = {}, r = 0;
    bool t = false;
    ASSERT_TRUE(tx::ModelRef(m).sample(s, nullptr, 0, 0, rng, next, r, t));
    EXPECT_FALSE(t) << mode;
    EXPECT_EQ(r, -1);
    ASSERT_TRUE(tx::ModelRef(m).sample(s, nullptr, 0, 1, rng, next, r, t));
    EXPECT_TRUE(t) << mode;
    EXPECT_EQ(r, 0);
  }
}

// Eq. 19: members that learned from different experiences disagree; members
// that all saw the same deterministic effect do not.
TEST_F(ModelTest, DisagreementAndVarianceAcrossMembers) {
  REQUIRE_LEARNER("random_forest");
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 1);
  const std::string forest =
      "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6, feature_drop: 0.0, "
      "tree: c45_tree}}}";
  std::vector<tx::Experience> same, noisy;
  tx::Rng gen(8);
  for (int i = 0; i < 40; ++i) same.push_back(exp1({5}, {}, 0, {6}));
  for (int i = 0; i < 6; ++i) noisy.push_back(exp1({5}, {}, 0, {gen.bernoulli(0.5) ? 6.0 : 4.0}));
  noisy.push_back(exp1({5}, {}, 0, {6}));
  noisy.push_back(exp1({5}, {}, 0, {4}));
  const double s[1] = {5};

  tx::Object a = make_model(spec, forest, 0, 3);
  tx::ModelRef(a).update(same);
  const tx::ModelStats sa = tx::ModelRef(a).stats(s, nullptr, 0, 0);
  EXPECT_EQ(sa.members, 5u);
  EXPECT_NEAR(sa.disagreement, 0.0, 1e-12);
  EXPECT_NEAR(sa.variance, 0.0, 1e-12);

  double max_d = 0, max_v = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {  // any seed; the maximum avoids a lucky split
    tx::Object b = make_model(spec, forest, 0, seed);
    tx::ModelRef(b).update(noisy);
    const tx::ModelStats sb = tx::ModelRef(b).stats(s, nullptr, 0, 0);
    EXPECT_GE(sb.disagreement, 0.0);
    max_d = std::max(max_d, sb.disagreement);
    max_v = std::max(max_v, sb.variance);
  }
  EXPECT_GT(max_d, 0.01);
  EXPECT_GT(max_v, 0.0);
  EXPECT_LT(max_v, 4.0);  // member means lie in [-1, 1]
}

// A single learner has one member and nothing to disagree with; its variance
// is its own predictive distribution's (here a leaf's changes, +1 and -1).
TEST_F(ModelTest, SingleLearnerStats) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 2);
  std::vector<tx::Experience> data = {exp1({5}, {}, 0, {6}), exp1({5}, {}, 0, {4})};
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  tx::ModelRef(m).update(data);
  const double s[1] = {5};
  const tx::ModelStats st = tx::ModelRef(m).stats(s, nullptr, 0, 0);
  EXPECT_EQ(st.members, 1u);
  EXPECT_EQ(st.disagreement, 0.0);
  EXPECT_EQ(st.variance, 1.0);
  EXPECT_EQ(st.visits, 2.0);
}

// A Gaussian process's predictive variance reaches the explorers: larger
// where it has seen nothing.
TEST_F(ModelTest, GaussianProcessVarianceGrowsAwayFromTheData) {
  REQUIRE_LEARNER("gp_regression");
  const auto spec = make_spec({{"x", 0, 10, false}}, 1);
  tx::Object m = make_model(spec, "{learner: {name: gp_regression, params: {length_scales: [0.1]}}}");
  std::vector<tx::Experience> data;
  for (int i = 0; i < 10; ++i) data.push_back(exp1({1.0 + 0.2 * i}, {}, 0, {1.5 + 0.2 * i}));
  tx::ModelRef(m).update(data);
  const double near[1] = {2.0}, far[1] = {9.0};
  const double v_near = tx::ModelRef(m).stats(near, nullptr, 0, 0).variance;
  const double v_far = tx::ModelRef(m).stats(far, nullptr, 0, 0).variance;
  EXPECT_GT(v_far, 10 * v_near) << v_near << " near, " << v_far << " far";
  uint32_t bits = 0;
  ASSERT_TRUE(tx::ModelRef(m).stats_provided(bits));
  EXPECT_TRUE(bits & TX_STATS_VARIANCE);
}

// org.texplore.model.stats: a forest reports every statistic, a single tree
// per feature everything but the disagreement, which needs members.
TEST_F(ModelTest, StatsProvidedDependOnMembers) {
  REQUIRE_LEARNER("random_forest");
  const auto spec = make_spec({{"x", 0, 10, true}}, 2);
  uint32_t bits = 0;
  tx::Object forest = make_model(spec, "{learner: {name: random_forest, params: {trees: 4}}}");
  ASSERT_TRUE(tx::ModelRef(forest).stats_provided(bits));
  EXPECT_EQ(bits, TX_STATS_VARIANCE | TX_STATS_DISAGREEMENT | TX_STATS_NOVELTY | TX_STATS_VISITS);
  EXPECT_EQ(tx::ModelRef(forest).num_members(), 4u);
  tx::Object tree = make_model(spec, "{learner: c45_tree}");
  ASSERT_TRUE(tx::ModelRef(tree).stats_provided(bits));
  EXPECT_EQ(bits, TX_STATS_VARIANCE | TX_STATS_NOVELTY | TX_STATS_VISITS);
  EXPECT_EQ(tx::ModelRef(tree).num_members(), 1u);
}

// Member j answers from tree j of every forest alone (Alg. 5.1's tree_curr):
// a tree the only example did not reach has no prediction, though the
// aggregate (Eq. 16) has one.
TEST_F(ModelTest, MembersAnswerFromOneTreeEach) {
  REQUIRE_LEARNER("random_forest");
  const auto spec = make_spec({{"x", 0, 10, true}}, 1);
  const double s[1] = {5};
  bool some_unknown = false;
  for (uint64_t seed = 1; seed <= 20 && !some_unknown; ++seed) {
    tx::Object m = make_model(spec, "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.5}}}", 0, seed);
    const tx::ModelRef M(m);
    M.update({exp1({5}, {}, 0, {6}, -1)});
    tx::Rng rng(seed);
    double next[1] = {0}, r = 0;
    bool t = false;
    if (!M.sample(s, nullptr, 0, 0, rng, next, r, t)) continue;  // no tree got it: nothing to compare
    uint32_t unknown = 0;
    for (uint32_t j = 0; j < 5; ++j) {
      next[0] = -7;
      if (!M.sample_member(j, s, nullptr, 0, 0, rng, next, r, t)) {
        ++unknown;
        EXPECT_EQ(next[0], -7) << "nothing written for an unknown member";
        continue;
      }
      EXPECT_EQ(next[0], 6);
      EXPECT_EQ(r, -1);
    }
    some_unknown = unknown > 0;
  }
  EXPECT_TRUE(some_unknown) << "in 20 seeds every tree got the example; the test shows nothing";
  tx::Object m = make_model(spec, "{learner: {name: random_forest, params: {trees: 5}}}");
  tx::Rng rng(1);
  double next[1], r;
  bool t;
  try {
    tx::ModelRef(m).sample_member(5, s, nullptr, 0, 0, rng, next, r, t);
    ADD_FAILURE() << "member 5 of 5 accepted";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_INVALID_ARGUMENT) << e.what();
    EXPECT_NE(std::string(e.what()).find("member 5"), std::string::npos) << e.what();
  }
}

// Eq. 16: the aggregate is the members' average, so the members' outcome
// frequencies average to the aggregate distribution's probabilities.
TEST_F(ModelTest, MemberDrawsAverageToTheAggregate) {
  REQUIRE_LEARNER("random_forest");
  const auto spec = make_spec({{"x", 0, 10, true}}, 1);
  std::vector<tx::Experience> noisy;
  tx::Rng gen(8);
  for (int i = 0; i < 12; ++i) noisy.push_back(exp1({5}, {}, 0, {gen.bernoulli(0.5) ? 6.0 : 4.0}));
  tx::Object m = make_model(spec, "{learner: {name: random_forest, params: {trees: 5, sample_prob: 0.6}}}", 0, 4);
  const tx::ModelRef M(m);
  M.update(noisy);
  const double s[1] = {5};
  std::vector<double> dist;
  uint32_t count = 0;
  ASSERT_TRUE(M.distribution(s, nullptr, 0, 0, 1, dist, count));
  double p6 = 0;
  for (uint32_t o = 0; o < count; ++o)
    if (dist[o * 4 + 3] == 6) p6 += dist[o * 4];
  constexpr int kDraws = 4000;
  tx::Rng rng(12);
  double mean = 0;
  std::vector<double> per_member;
  for (uint32_t j = 0; j < 5; ++j) {
    int six = 0, known = 0;
    for (int i = 0; i < kDraws; ++i) {
      double next[1], r;
      bool t;
      if (!M.sample_member(j, s, nullptr, 0, 0, rng, next, r, t)) continue;
      ++known;
      six += next[0] == 6;
    }
    ASSERT_EQ(known, kDraws);
    per_member.push_back(static_cast<double>(six) / kDraws);
    mean += per_member.back() / 5;
  }
  // Each member's frequency is within 5 sigma of its own p; so is their mean.
  EXPECT_NEAR(mean, p6, 5 * std::sqrt(0.25 / (5.0 * kDraws)));
}

// Eq. 21: L1 distance to the nearest state where the same action was taken,
// each feature normalised by the env's range.
TEST_F(ModelTest, NoveltyGrowsWithDistance) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}, {"y", 0, 20, false}}, 2);
  std::vector<tx::Experience> data;
  for (int i = 0; i <= 2; ++i) data.push_back(exp1({1.0 * i, 0.0}, {}, 0, {1.0 * i, 0.0}));
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  tx::ModelRef(m).update(data);
  double last = -1;
  for (double x : {2.0, 3.0, 5.0, 9.0}) {
    const double s[2] = {x, 4.0};
    const double nov = tx::ModelRef(m).stats(s, nullptr, 0, 0).novelty;
    EXPECT_NEAR(nov, (x - 2.0) / 10.0 + 4.0 / 20.0, 1e-12);
    EXPECT_GT(nov, last);
    last = nov;
  }
  const double s0[2] = {1, 0};
  EXPECT_EQ(tx::ModelRef(m).stats(s0, nullptr, 0, 0).novelty, 0.0);
  EXPECT_EQ(tx::ModelRef(m).stats(s0, nullptr, 0, 0).visits, 1.0);
  // Action 1 was never taken: the largest normalised distance, num_features.
  EXPECT_EQ(tx::ModelRef(m).stats(s0, nullptr, 0, 1).novelty, 2.0);
  EXPECT_EQ(tx::ModelRef(m).stats(s0, nullptr, 0, 1).visits, 0.0);
}

TEST_F(ModelTest, CopyIsIndependent) {
  REQUIRE_LEARNER("c45_tree");
  const auto spec = make_spec({{"x", 0, 10, true}}, 1);
  tx::Object m = make_model(spec, "{learner: c45_tree}");
  tx::Object c = m;  // deep copy through the host
  tx::ModelRef(c).update({exp1({5}, {}, 0, {6})});
  tx::Rng rng(1);
  const double s[1] = {5};
  double next[1] = {}, r = 0;
  bool t = false;
  EXPECT_FALSE(tx::ModelRef(m).sample(s, nullptr, 0, 0, rng, next, r, t));
  EXPECT_TRUE(tx::ModelRef(c).sample(s, nullptr, 0, 0, rng, next, r, t));
  tx::Object c2 = c;
  EXPECT_TRUE(tx::ModelRef(c2).sample(s, nullptr, 0, 0, rng, next, r, t));
  EXPECT_EQ(next[0], 6);
}

TEST_F(ModelTest, ConcurrentQueries) {
  REQUIRE_LEARNER("random_forest");
  const auto spec = make_spec({{"x", 0, 100, true}, {"y", 0, 100, true}}, 2);
  std::vector<tx::Experience> data;
  tx::Rng gen(1);
  for (int i = 0; i < 100; ++i) {
    const double x = static_cast<double>(gen.uniform_int(0, 99));
    const uint32_t a = gen.index(2);
    data.push_back(exp1({x, x}, {}, a, {std::min(100.0, x + a), x}));
  }
  tx::Object m = make_model(spec, "{learner: random_forest, synchronic_arcs: true}");
  tx::ModelRef(m).update(data);
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      tx::Rng rng(100 + t);
      for (int i = 0; i < 300; ++i) {
        const double s[2] = {static_cast<double>(i % 90), static_cast<double>(i % 90)};
        double next[2] = {}, r = 0;
        bool term;
        ok[t] += tx::ModelRef(m).sample(s, nullptr, 0, i % 2, rng, next, r, term);
        tx::ModelRef(m).stats(s, nullptr, 0, i % 2);
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(ok[t], 300);
}

TEST_F(ModelTest, RejectsBadParameters) {
  const auto spec = make_spec({{"x", 0, 10, true}}, 1);
  EXPECT_THROW(make_model(spec, "{terminal_mode: maybe}"), tx::Error);
  EXPECT_THROW(make_model(spec, "{max_outcomes: 0}"), tx::Error);
  EXPECT_THROW(make_model(spec, "{learner: no_such_learner}"), tx::Error);
  EXPECT_THROW(make_model(spec, "{learnr: c45_tree}"), tx::Error);
  EXPECT_THROW(make_model(spec, "{reward_inputs: next}"), tx::Error);
  EXPECT_THROW(make_model(spec, "{unknown: maybe}"), tx::Error);
}

}  // namespace

TEXPLORE_MODEL_CONFORMANCE(TexploreModelConformance, "texplore_model", "{}", "two_rooms", "{}", 0);
TEXPLORE_MODEL_CONFORMANCE(TexploreModelArcsHistoryConformance, "texplore_model",
                           "{learner: c45_tree, synchronic_arcs: true}", "two_rooms", "{}", 2);
TEXPLORE_MODEL_CONFORMANCE(TexploreModelTransitionRewardConformance, "texplore_model",
                           "{reward_inputs: transition}", "trap_room", "{}", 0);

// TX_MODEL_EXT_PROBABILITY: the probability of one next state is what the
// full distribution gives it (summed over rewards and terminal flags), with
// and without synchronic arcs, and 0 for a next state it never predicts.
TEST_F(ModelTest, NextStateProbabilityIsTheDistributionsAtThatState) {
  REQUIRE_LEARNER("random_forest");
  const auto spec = make_spec({{"x0", 0, 10, true}, {"x1", 0, 10, true}}, 2);
  std::vector<tx::Experience> data;
  tx::Rng gen(17);
  for (int i = 0; i < 200; ++i) {
    const double x0 = static_cast<double>(gen.uniform_int(1, 9)), x1 = static_cast<double>(gen.uniform_int(1, 9));
    const uint32_t a = static_cast<uint32_t>(i % 2);
    const double d = gen.bernoulli(0.3) ? 0.0 : (a == 0 ? 1.0 : -1.0);
    data.push_back(exp1({x0, x1}, {}, a, {x0 + d, gen.bernoulli(0.5) ? x1 : x1 + d}));
  }
  for (const char* arcs : {"false", "true"}) {
    tx::Object m = make_model(spec, std::string("{learner: {name: random_forest, params: {trees: 4}}, synchronic_arcs: ") +
                                        arcs + "}", 0, 7);
    tx::ModelRef M(m);
    ASSERT_NE(M.probability(), nullptr);
    M.update(data);
    std::vector<double> dist;
    for (double x0 : {2.0, 5.0, 9.0})
      for (uint32_t a = 0; a < 2; ++a) {
        const double s[2] = {x0, 4.0};
        uint32_t count = 0;
        ASSERT_TRUE(M.distribution(s, nullptr, 0, a, 2, dist, count));
        std::map<std::pair<double, double>, double> by_state;
        for (uint32_t k = 0; k < count; ++k) by_state[{dist[k * 5 + 3], dist[k * 5 + 4]}] += dist[k * 5];
        ASSERT_FALSE(by_state.empty());
        for (const auto& [next, p] : by_state) {
          const double ns[2] = {next.first, next.second};
          double q = -1;
          ASSERT_TRUE(M.next_state_probability(s, nullptr, 0, a, ns, q));
          EXPECT_NEAR(q, p, 1e-12) << "arcs " << arcs << ", s = (" << x0 << ", 4), a = " << a;
        }
        const double never[2] = {0.0, 10.0};
        double q = -1;
        ASSERT_TRUE(M.next_state_probability(s, nullptr, 0, a, never, q));
        EXPECT_EQ(q, 0.0);
      }
  }
  // Before any update it has no prediction.
  tx::Object fresh = make_model(spec, "{learner: random_forest}");
  const double s[2] = {1, 1};
  double q = -1;
  EXPECT_FALSE(tx::ModelRef(fresh).next_state_probability(s, nullptr, 0, 0, s, q));
}
