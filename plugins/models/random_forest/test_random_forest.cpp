// Behaviour of the random_forest learner through the real ABI (book Alg.
// 4.3 / A.4, Eq. 16).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

tx::Object make(const std::string& yaml, uint32_t n, uint64_t seed = 1) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = seed;
  for (uint32_t j = 0; j < n; ++j) req.inputs.push_back({"x" + std::to_string(j), 0, 10, false});
  return runtime().create(TX_KIND_LEARNER, "random_forest", req);
}

struct Data {
  uint32_t n = 0;
  std::vector<double> x, y;
  void add(const std::vector<double>& in, double out) {
    x.insert(x.end(), in.begin(), in.end());
    y.push_back(out);
  }
  uint32_t size() const { return static_cast<uint32_t>(y.size()); }
};

void train(const tx::Object& o, const Data& d) {
  tx::LearnerRef(o).update(d.x.data(), d.y.data(), d.size());
}

std::vector<tx_outcome> predict(const tx::Object& o, const std::vector<double>& x) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(o).predict(x.data(), d);
  return d;
}

std::vector<tx_outcome> member(const tx::Object& o, uint32_t i, const std::vector<double>& x) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(o).predict_member(i, x.data(), d);
  return d;
}

std::vector<double> flat(const std::vector<tx_outcome>& d) {
  std::vector<double> v;
  for (const auto& o : d) v.insert(v.end(), {o.value, o.probability});
  return v;
}

// y depends on x0 > 5 and, stochastically, on x1; x2 is noise.
Data mixed_data(int count = 400) {
  Data d;
  d.n = 3;
  tx::Rng rng(17);
  for (int i = 0; i < count; ++i) {
    std::vector<double> x = {double(rng.uniform_int(0, 9)), double(rng.uniform_int(0, 9)),
                             double(rng.uniform_int(0, 9))};
    double y = x[0] > 5 ? 1.0 : 0.0;
    if (x[1] > 6 && rng.bernoulli(0.5)) y += 1.0;
    d.add(x, y);
  }
  return d;
}

std::vector<std::vector<double>> grid() {
  std::vector<std::vector<double>> g;
  for (double a : {0.0, 3.0, 5.0, 6.0, 9.0})
    for (double b : {0.0, 4.0, 7.0, 9.0})
      for (double c : {0.0, 5.0, 9.0}) g.push_back({a, b, c});
  return g;
}

TEST(RandomForest, MembersAgreeWithFullSamplingAndNoDrop) {
  tx::Object f = make("{sample_prob: 1, feature_drop: 0}", 3);
  train(f, mixed_data());
  tx::LearnerRef l(f);
  ASSERT_EQ(l.members(), 5u);
  for (const auto& x : grid()) {
    const auto m0 = flat(member(f, 0, x));
    ASSERT_FALSE(m0.empty());
    for (uint32_t i = 1; i < 5; ++i) EXPECT_EQ(flat(member(f, i, x)), m0) << "member " << i;
    EXPECT_EQ(flat(predict(f, x)), m0) << "the average of equal members is that member";
  }
}

// The member's own feature_drop is overridden by the forest's (here 0).
TEST(RandomForest, ForestFeatureDropOverridesTheMembers) {
  tx::Object f = make("{sample_prob: 1, feature_drop: 0, tree: {name: c45_tree, params: {feature_drop: 0.9}}}", 3);
  train(f, mixed_data());
  for (const auto& x : grid())
    for (uint32_t i = 1; i < 5; ++i) EXPECT_EQ(flat(member(f, i, x)), flat(member(f, 0, x)));
}

// Alg. A.4 line 8: each example reaches each tree with probability w. With
// unique inputs and outputs a C4.5 tree answers x = i with certainty exactly
// when it saw example i.
TEST(RandomForest, EachMemberSeesAboutSampleProbOfTheExamples) {
  Data d;
  d.n = 1;
  for (int i = 0; i < 1000; ++i) d.add({double(i)}, double(i));
  tx::Object f = make("{feature_drop: 0}", 1, 3);  // sample_prob defaults to 0.6
  train(f, d);
  std::vector<std::vector<bool>> seen(5, std::vector<bool>(1000));
  for (uint32_t m = 0; m < 5; ++m) {
    int count = 0;
    for (int i = 0; i < 1000; ++i) {
      const auto p = member(f, m, {double(i)});
      ASSERT_EQ(p.size(), 1u);
      seen[m][i] = p[0].value == i;
      count += seen[m][i];
    }
    EXPECT_NEAR(count / 1000.0, 0.6, 0.06) << "member " << m;
  }
  // Independent draws: two members share about w^2 = 36% of the examples.
  int both = 0;
  for (int i = 0; i < 1000; ++i) both += seen[0][i] && seen[1][i];
  EXPECT_NEAR(both / 1000.0, 0.36, 0.06);
}

TEST(RandomForest, FeatureDropMakesMembersDiffer) {
  tx::Object f = make("{sample_prob: 1, feature_drop: 0.5}", 3);
  train(f, mixed_data());
  int differing = 0;
  for (const auto& x : grid())
    for (uint32_t i = 1; i < 5; ++i) differing += flat(member(f, i, x)) != flat(member(f, 0, x));
  EXPECT_GT(differing, 0) << "with f = 0.5 all five members answered alike everywhere";
}

// Eq. 16: the forest's distribution is the average of its members'.
TEST(RandomForest, PredictIsTheAverageOfTheMembers) {
  tx::Object f = make("{}", 3, 9);
  train(f, mixed_data());
  for (const auto& x : grid()) {
    std::map<double, double> avg;
    for (uint32_t i = 0; i < 5; ++i)
      for (const auto& o : member(f, i, x)) avg[o.value] += o.probability / 5;
    const auto p = predict(f, x);
    ASSERT_EQ(p.size(), avg.size());
    size_t k = 0;
    double total = 0;
    for (const auto& [v, prob] : avg) {
      EXPECT_EQ(p[k].value, v);
      EXPECT_NEAR(p[k].probability, prob, 1e-12);
      total += p[k].probability;
      ++k;
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
}

Data noisy_line() {
  Data d;
  d.n = 2;
  tx::Rng rng(23);
  for (int i = 0; i < 300; ++i) {
    const double a = rng.uniform(0, 10), b = rng.uniform(0, 10);
    d.add({a, b}, 0.5 * a + rng.normal(0, 0.5));
  }
  return d;
}

// Alg. A.4 line 14: sample() asks one member chosen uniformly; with M5
// members each predicts one value, so the draws hit each member's value
// about 1/m of the time, and predict() holds all m values at 1/m each.
TEST(RandomForest, SampleAsksOneRandomMember) {
  tx::Object f = make("{tree: m5_tree}", 2, 4);
  train(f, noisy_line());
  const std::vector<double> x = {4.2, 7.7};
  std::vector<double> values;
  for (uint32_t i = 0; i < 5; ++i) {
    const auto m = member(f, i, x);
    ASSERT_EQ(m.size(), 1u);
    values.push_back(m[0].value);
  }
  const auto p = predict(f, x);
  ASSERT_EQ(p.size(), 5u) << "members trained on different examples predict different values";
  for (const auto& o : p) EXPECT_NEAR(o.probability, 0.2, 1e-12);
  std::map<double, int> hits;
  tx::Rng rng(99);
  const int draws = 10000;
  for (int k = 0; k < draws; ++k) {
    double v = 0;
    ASSERT_TRUE(tx::LearnerRef(f).sample(x.data(), rng, v));
    ++hits[v];
  }
  ASSERT_EQ(hits.size(), 5u);
  for (double v : values) EXPECT_NEAR(hits[v] / double(draws), 0.2, 0.02) << v;
}

TEST(RandomForest, SampleIsReproducibleForAnRngSeed) {
  tx::Object f = make("{}", 3, 2);
  train(f, mixed_data());
  auto draws = [&](uint64_t seed) {
    tx::Rng rng(seed);
    std::vector<double> v;
    for (const auto& x : grid())
      for (int k = 0; k < 10; ++k) {
        double s = 0;
        EXPECT_TRUE(tx::LearnerRef(f).sample(x.data(), rng, s));
        v.push_back(s);
      }
    return v;
  };
  EXPECT_EQ(draws(5), draws(5));
  EXPECT_NE(draws(5), draws(6));
}

TEST(RandomForest, SameSeedSameForest) {
  tx::Object a = make("{}", 3, 8), b = make("{}", 3, 8), c = make("{}", 3, 9);
  for (const tx::Object* o : {&a, &b, &c}) train(*o, mixed_data());
  bool differs = false;
  for (const auto& x : grid()) {
    for (uint32_t i = 0; i < 5; ++i) {
      EXPECT_EQ(flat(member(a, i, x)), flat(member(b, i, x)));
      differs = differs || flat(member(a, i, x)) != flat(member(c, i, x));
    }
  }
  EXPECT_TRUE(differs) << "another seed routed the examples identically";
}

TEST(RandomForest, CopyIsIndependent) {
  tx::Object f = make("{tree: m5_tree}", 2);
  train(f, noisy_line());
  std::vector<std::vector<double>> before;
  for (double a : {1.0, 5.0, 9.0}) before.push_back(flat(predict(f, {a, 3.0})));
  tx::Object copy = f;
  Data more;
  more.n = 2;
  for (int i = 0; i < 200; ++i) more.add({double(i % 10), 3.0}, 100.0);
  train(copy, more);
  size_t k = 0;
  for (double a : {1.0, 5.0, 9.0}) {
    EXPECT_EQ(flat(predict(f, {a, 3.0})), before[k]) << "updating the copy changed the original";
    EXPECT_NE(flat(predict(copy, {a, 3.0})), before[k]) << "the copy did not learn";
    ++k;
  }
}

TEST(RandomForest, PredictsOnceAnyMemberCan) {
  tx::Object f = make("{sample_prob: 0.3}", 1, 6);
  const double x = 1.0, y = 2.0;
  tx::LearnerRef l(f);
  std::vector<tx_outcome> d;
  // Feed single examples until some member has one.
  for (int i = 0; i < 50 && d.empty(); ++i) {
    l.update(&x, &y, 1);
    l.predict(&x, d);
  }
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].value, 2.0);
  EXPECT_EQ(d[0].probability, 1.0);
  tx::Rng rng(1);
  for (int k = 0; k < 20; ++k) {
    double v = 0;
    ASSERT_TRUE(l.sample(&x, rng, v));
    EXPECT_EQ(v, 2.0);
  }
}

TEST(RandomForest, UnknownMemberLearnerIsRefused) {
  try {
    tx::Object f = make("{tree: no_such_learner}", 2);
    ADD_FAILURE() << "accepted an unknown member learner";
  } catch (const tx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_learner"), std::string::npos) << e.what();
  }
}

}  // namespace

TEXPLORE_LEARNER_CONFORMANCE(RandomForestConformance, "random_forest", "{}", 3);
TEXPLORE_LEARNER_CONFORMANCE(RandomForestM5Conformance, "random_forest",
                             "{tree: {name: m5_tree, params: {min_examples_to_split: 6}}}", 3);
