// Behaviour of the c45_tree learner through the real ABI (book §4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

// The conformance suites' Runtime: one per test process.
texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

tx::Object make(const std::string& yaml, uint32_t n, uint64_t seed = 1) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = seed;
  for (uint32_t j = 0; j < n; ++j) req.inputs.push_back({"x" + std::to_string(j), 0, 10, false});
  return runtime().create(TX_KIND_LEARNER, "c45_tree", req);
}

std::vector<tx_outcome> predict(const tx::Object& o, const std::vector<double>& x) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(o).predict(x.data(), d);
  return d;
}

// Row-major data set.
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

void train_one_by_one(const tx::Object& o, const Data& d) {
  for (uint32_t i = 0; i < d.size(); ++i)
    tx::LearnerRef(o).update(d.x.data() + static_cast<size_t>(i) * d.n, &d.y[i], 1);
}

bool same(const std::vector<tx_outcome>& a, const std::vector<tx_outcome>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].value != b[i].value || a[i].probability != b[i].probability) return false;
  return true;
}

std::string show(const std::vector<tx_outcome>& d) {
  std::string s = "{";
  for (const auto& o : d) s += " " + std::to_string(o.value) + ":" + std::to_string(o.probability);
  return s + " }";
}

// Output depends only on input 2 > 3.5; inputs 0 and 1 are noise.
TEST(C45Tree, NumericSplitOnTheRelevantInputIgnoresNoise) {
  tx::Rng rng(11);
  Data d;
  d.n = 3;
  for (int i = 0; i < 300; ++i) {
    const double x2 = rng.uniform(0, 10);
    d.add({rng.uniform(0, 10), rng.uniform(0, 10), x2}, x2 > 3.5 ? 1.0 : 0.0);
  }
  tx::Object t = make("{}", 3);
  train(t, d);
  for (double x2 : {0.0, 1.0, 2.5, 3.2, 3.8, 5.0, 7.5, 10.0, -4.0, 20.0}) {
    for (double noise : {-5.0, 0.0, 2.0, 5.0, 8.0, 15.0}) {
      const auto p = predict(t, {noise, 10.0 - noise, x2});
      ASSERT_EQ(p.size(), 1u) << "x2 = " << x2 << " noise " << noise << ": " << show(p);
      EXPECT_EQ(p[0].value, x2 > 3.5 ? 1.0 : 0.0) << "x2 = " << x2 << ", noise " << noise;
      EXPECT_EQ(p[0].probability, 1.0);
    }
  }
}

// y = 1 exactly when x0 = 3: a categorical test (x = c), not a numeric band.
TEST(C45Tree, CategoricalSplit) {
  tx::Rng rng(5);
  Data d;
  d.n = 2;
  for (int i = 0; i < 200; ++i) {
    const double x0 = static_cast<double>(rng.uniform_int(0, 6));
    d.add({x0, static_cast<double>(rng.uniform_int(0, 6))}, x0 == 3 ? 1.0 : 0.0);
  }
  tx::Object t = make("{}", 2);
  train(t, d);
  for (double x1 : {0.0, 3.0, 6.0}) {
    auto p = predict(t, {3.0, x1});
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].value, 1.0);
    for (double x0 : {0.0, 2.0, 2.5, 3.5, 4.0, 6.0}) {
      p = predict(t, {x0, x1});
      ASSERT_EQ(p.size(), 1u);
      // 2.5 and 3.5 were never seen: only a test "x0 = 3" sends them to 0.
      EXPECT_EQ(p[0].value, 0.0) << "x0 = " << x0;
    }
  }
}

// A leaf predicts the ratio of the outcomes that reached it (Fig. 4.1).
TEST(C45Tree, LeafPredictsOutcomeRatios) {
  Data d;
  d.n = 1;
  for (int rep = 0; rep < 10; ++rep) {
    d.add({0.0}, 0.0);
    for (double y : {1.0, -1.0, 1.0, 1.0}) d.add({1.0}, y);
  }
  tx::Object t = make("{}", 1);
  train_one_by_one(t, d);
  auto p = predict(t, {1.0});
  ASSERT_EQ(p.size(), 2u) << show(p);
  EXPECT_EQ(p[0].value, -1.0);  // sorted by value
  EXPECT_DOUBLE_EQ(p[0].probability, 0.25);
  EXPECT_EQ(p[1].value, 1.0);
  EXPECT_DOUBLE_EQ(p[1].probability, 0.75);
  p = predict(t, {0.0});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].value, 0.0);

  tx::Rng rng(3);
  const double x = 1.0;
  int ones = 0;
  const int draws = 8000;
  for (int i = 0; i < draws; ++i) {
    double v = 0;
    ASSERT_TRUE(tx::LearnerRef(t).sample(&x, rng, v));
    ASSERT_TRUE(v == 1.0 || v == -1.0);
    ones += v == 1.0;
  }
  EXPECT_NEAR(ones / static_cast<double>(draws), 0.75, 0.03);
}

// Grid of inputs: the training values and values between and beyond them.
std::vector<std::vector<double>> grid(uint32_t n, const std::vector<double>& values) {
  std::vector<std::vector<double>> g{{}};
  for (uint32_t j = 0; j < n; ++j) {
    std::vector<std::vector<double>> next;
    for (const auto& p : g)
      for (double v : values) {
        auto q = p;
        q.push_back(v);
        next.push_back(q);
      }
    g.swap(next);
  }
  return g;
}

void expect_same_trees(const tx::Object& a, const tx::Object& b, uint32_t n,
                       const std::vector<double>& values, const std::string& what) {
  int differing = 0;
  for (const auto& x : grid(n, values)) {
    const auto pa = predict(a, x), pb = predict(b, x);
    if (!same(pa, pb) && differing++ < 5)
      ADD_FAILURE() << what << ": at (" << x[0] << ", " << x[1] << ", ...) " << show(pa)
                    << " vs " << show(pb);
  }
  EXPECT_EQ(differing, 0) << what;
  // The same queries draw the same samples.
  tx::Rng ra(9), rb(9);
  for (const auto& x : grid(n, values)) {
    double va = 0, vb = 0;
    ASSERT_EQ(tx::LearnerRef(a).sample(x.data(), ra, va), tx::LearnerRef(b).sample(x.data(), rb, vb));
    ASSERT_EQ(va, vb);
  }
}

// §4.1's incremental update gives the tree a batch build gives: a fresh
// learner trained with one update() call builds from the root in one pass.
void incremental_equals_batch(const std::string& yaml, bool integer_inputs) {
  tx::Rng rng(21);
  Data d;
  d.n = 3;
  for (int i = 0; i < 500; ++i) {
    std::vector<double> x(3);
    for (auto& v : x) v = integer_inputs ? static_cast<double>(rng.uniform_int(0, 4)) : rng.uniform(0, 4);
    double y = (x[0] + x[1] > 4 ? 1.0 : 0.0) + (x[2] > 2.5 ? 2.0 : 0.0);
    if (rng.bernoulli(0.2)) y = static_cast<double>(rng.uniform_int(-1, 3));
    d.add(x, y);
  }
  tx::Object batch = make(yaml, 3, 7), inc = make(yaml, 3, 7), chunks = make(yaml, 3, 7);
  train(batch, d);
  train_one_by_one(inc, d);
  // Mixed chunk sizes exercise both the per-example and the rebuild paths.
  uint32_t at = 0;
  while (at < d.size()) {
    const uint32_t c = std::min<uint32_t>(d.size() - at, static_cast<uint32_t>(rng.uniform_int(1, 40)));
    tx::LearnerRef(chunks).update(d.x.data() + static_cast<size_t>(at) * 3, &d.y[at], c);
    at += c;
  }
  const std::vector<double> values = {-1, 0, 0.5, 1, 1.7, 2, 2.5, 3, 3.3, 4, 5};
  expect_same_trees(inc, batch, 3, values, "one by one vs batch (" + yaml + ")");
  expect_same_trees(chunks, batch, 3, values, "chunks vs batch (" + yaml + ")");
}

TEST(C45Tree, IncrementalEqualsBatchOnIntegerInputs) { incremental_equals_batch("{}", true); }
TEST(C45Tree, IncrementalEqualsBatchOnRealInputs) { incremental_equals_batch("{}", false); }
TEST(C45Tree, IncrementalEqualsBatchWithFeatureDrop) {
  incremental_equals_batch("{feature_drop: 0.4}", true);
  incremental_equals_batch("{feature_drop: 0.4}", false);
}
TEST(C45Tree, IncrementalEqualsBatchWithLimits) {
  incremental_equals_batch("{max_depth: 3, min_examples_to_split: 10}", false);
}

// split_recheck g > 0 (lazy): a node re-checks its split only once its
// examples grew by g since its last check, every example while it holds
// fewer than 1/g. With every node that small the tree is still exact.
// `count` examples of 3 integer inputs in [0, top], labelled by `label`.
template <class Label>
Data integer_data(uint64_t seed, int count, int top, Label label) {
  tx::Rng rng(seed);
  Data d;
  d.n = 3;
  for (int i = 0; i < count; ++i) {
    std::vector<double> x(3);
    for (auto& v : x) v = static_cast<double>(rng.uniform_int(0, top));
    d.add(x, label(x, rng));
  }
  return d;
}

TEST(C45Tree, LazyTreeIsExactWhileEveryNodeIsSmall) {
  const Data d = integer_data(5, 19, 4, [](const std::vector<double>& x, tx::Rng&) {
    return x[0] + x[1] > 4 ? 1.0 : 0.0;
  });
  tx::Object batch = make("{}", 3, 7), lazy = make("{split_recheck: 0.05}", 3, 7);
  train(batch, d);
  train_one_by_one(lazy, d);
  expect_same_trees(lazy, batch, 3, {0, 1, 2, 3, 4, 5}, "lazy, nodes below 1/g");
}

// A leaf checked at 100 examples splits off a new kind of example at once
// when exact, and only at its 10th (100 * 0.1) when lazy; until then it
// predicts the mixture.
TEST(C45Tree, LazyLeafWaitsForItsShareOfNewExamples) {
  Data base;
  base.n = 1;
  for (int i = 0; i < 100; ++i) base.add({static_cast<double>(i % 5)}, 0.0);
  tx::Object exact = make("{}", 1), lazy = make("{split_recheck: 0.1}", 1);
  train(exact, base);
  train(lazy, base);
  const std::vector<double> far = {9.0};
  const double x9 = 9.0, y1 = 1.0;
  for (int k = 1; k <= 10; ++k) {
    tx::LearnerRef(exact).update(&x9, &y1, 1);
    tx::LearnerRef(lazy).update(&x9, &y1, 1);
    ASSERT_TRUE(same(predict(exact, far), {{1.0, 1.0}})) << k << ": " << show(predict(exact, far));
    if (k < 10) {
      const std::vector<tx_outcome> mix = {{0.0, 100.0 / (100 + k)}, {1.0, k / (100.0 + k)}};
      ASSERT_TRUE(same(predict(lazy, far), mix)) << k << ": " << show(predict(lazy, far));
    } else {
      ASSERT_TRUE(same(predict(lazy, far), {{1.0, 1.0}})) << k << ": " << show(predict(lazy, far));
    }
  }
  EXPECT_TRUE(same(predict(lazy, {2.0}), {{0.0, 1.0}}));
}

// A copy carries the lazy tree's check schedule: the copy and the original
// answer alike after the same further examples, as RTMBA's model copies must.
TEST(C45Tree, LazyTreeCopyContinuesLikeTheOriginal) {
  const Data d = integer_data(8, 1500, 6, [](const std::vector<double>& x, tx::Rng& rng) {
    const double y = (x[0] > 3 ? 1.0 : 0.0) + (x[1] == 2 ? 2.0 : 0.0);
    return rng.bernoulli(0.1) ? 5.0 : y;
  });
  tx::Object a = make("{split_recheck: 0.2}", 3, 4), again = make("{split_recheck: 0.2}", 3, 4);
  for (uint32_t i = 0; i < 700; ++i) tx::LearnerRef(a).update(&d.x[3 * i], &d.y[i], 1);
  tx::Object b = a;  // a deep copy through the plugin
  for (uint32_t i = 700; i < d.size(); ++i) {
    tx::LearnerRef(a).update(&d.x[3 * i], &d.y[i], 1);
    tx::LearnerRef(b).update(&d.x[3 * i], &d.y[i], 1);
  }
  train_one_by_one(again, d);
  const std::vector<double> values = {-1, 0, 1, 2, 3, 4, 5, 6, 7};
  expect_same_trees(a, b, 3, values, "copy vs original");
  expect_same_trees(a, again, 3, values, "rerun vs original");
  // And it learned the rule where the data is clean enough.
  const auto p = predict(a, {5, 2, 0});
  double top = 0, at = 0;
  for (const auto& o : p)
    if (o.probability > top) top = o.probability, at = o.value;
  EXPECT_EQ(at, 3.0) << show(p);
}

TEST(C45Tree, SplitRecheckOutsideZeroToOneIsRefused) {
  try {
    make("{split_recheck: 1.5}", 2);
    FAIL() << "accepted split_recheck 1.5";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("split_recheck"), std::string::npos) << e.what();
  }
}

// y = (x0 > 5 and x1 > 5) needs two levels of tests.
Data and_data() {
  Data d;
  d.n = 2;
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) d.add({double(a), double(b)}, a > 5 && b > 5 ? 1.0 : 0.0);
  return d;
}

TEST(C45Tree, MaxDepthLimitsTheTree) {
  tx::Object deep = make("{}", 2), shallow = make("{max_depth: 1}", 2);
  train(deep, and_data());
  train(shallow, and_data());
  for (double a : {0.0, 9.0})
    for (double b : {0.0, 9.0}) {
      const auto p = predict(deep, {a, b});
      ASSERT_EQ(p.size(), 1u);
      EXPECT_EQ(p[0].value, a > 5 && b > 5 ? 1.0 : 0.0);
    }
  // One test cannot isolate the corner: some leaf stays mixed.
  bool mixed = false;
  for (double a : {0.0, 9.0})
    for (double b : {0.0, 9.0}) mixed = mixed || predict(shallow, {a, b}).size() > 1;
  EXPECT_TRUE(mixed);
}

TEST(C45Tree, MinExamplesToSplit) {
  tx::Object t = make("{min_examples_to_split: 101}", 2);
  train(t, and_data());  // 100 examples: the root stays a leaf
  const auto p = predict(t, {9.0, 9.0});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[1].probability, 16.0 / 100.0);
}

TEST(C45Tree, FeatureDropIsSeeded) {
  Data d;
  d.n = 3;
  tx::Rng rng(2);
  for (int i = 0; i < 300; ++i) {
    std::vector<double> x = {double(rng.uniform_int(0, 9)), double(rng.uniform_int(0, 9)),
                             double(rng.uniform_int(0, 9))};
    d.add(x, x[0] > 4 ? 1.0 : 0.0);
  }
  const std::vector<double> values = {0, 2, 4, 5, 7, 9};
  auto answers = [&](uint64_t seed) {
    tx::Object t = make("{feature_drop: 0.7}", 3, seed);
    train(t, d);
    std::vector<double> out;
    for (const auto& x : grid(3, values))
      for (const auto& o : predict(t, x)) out.insert(out.end(), {o.value, o.probability});
    return out;
  };
  EXPECT_EQ(answers(4), answers(4));
  bool differ = false;
  for (uint64_t s = 5; s < 12 && !differ; ++s) differ = answers(s) != answers(4);
  EXPECT_TRUE(differ) << "feature_drop 0.7 gave the same tree for 8 seeds";
}

TEST(C45Tree, RefusesNonFiniteExamples) {
  tx::Object t = make("{}", 2);
  const double x[2] = {1.0, std::nan("")};
  const double y = 1.0;
  try {
    tx::LearnerRef(t).update(x, &y, 1);
    ADD_FAILURE() << "accepted a NaN input";
  } catch (const tx::Error& e) {
    EXPECT_EQ(e.status(), TX_ERR_INVALID_ARGUMENT) << e.what();
  }
  EXPECT_TRUE(predict(t, {1.0, 1.0}).empty());
}

}  // namespace

TEXPLORE_LEARNER_CONFORMANCE(C45TreeConformance, "c45_tree", "{}", 3);
TEXPLORE_LEARNER_CONFORMANCE(C45TreeDropConformance, "c45_tree", "{feature_drop: 0.3}", 3);
TEXPLORE_LEARNER_CONFORMANCE(C45TreeLazyConformance, "c45_tree", "{split_recheck: 0.1}", 3);
