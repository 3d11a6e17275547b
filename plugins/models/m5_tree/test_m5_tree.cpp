// Behaviour of the m5_tree learner through the real ABI (book §4.1.1).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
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
  for (uint32_t j = 0; j < n; ++j) req.inputs.push_back({"x" + std::to_string(j), -1, 1, false});
  return runtime().create(TX_KIND_LEARNER, "m5_tree", req);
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

void train_one_by_one(const tx::Object& o, const Data& d) {
  for (uint32_t i = 0; i < d.size(); ++i)
    tx::LearnerRef(o).update(d.x.data() + static_cast<size_t>(i) * d.n, &d.y[i], 1);
}

// The single predicted value (and that it is a single value).
double value(const tx::Object& o, const std::vector<double>& x) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(o).predict(x.data(), d);
  EXPECT_EQ(d.size(), 1u);
  if (d.size() != 1) return std::nan("");
  EXPECT_EQ(d[0].probability, 1.0);
  return d[0].value;
}

double piecewise(double x) { return x < 0 ? 2 * x + 1 : -x + 1; }

// x0 on a grid over [-1, 1] (shuffled), x1 an irrelevant input.
Data piecewise_data() {
  Data d;
  d.n = 2;
  tx::Rng rng(4);
  std::vector<int> order(401);
  for (int i = 0; i < 401; ++i) order[i] = i;
  for (int i = 400; i > 0; --i) std::swap(order[i], order[rng.index(i + 1)]);
  for (int i : order) {
    const double x0 = -1.0 + i / 200.0;
    d.add({x0, rng.uniform(-1, 1)}, piecewise(x0));
  }
  return d;
}

// §4.1.1 / Fig. 4.2(b): a piecewise-linear fit with linear models in the
// leaves, which also extrapolate beyond the data.
void check_piecewise_fit(const tx::Object& t) {
  for (double x0 = -1.0; x0 <= 1.0; x0 += 0.0123) {
    if (std::fabs(x0) < 0.1) continue;  // the kink lies between two training inputs
    for (double x1 : {-1.0, 0.3, 1.0})
      EXPECT_NEAR(value(t, {x0, x1}), piecewise(x0), 1e-6) << "x0 = " << x0 << ", x1 = " << x1;
  }
  EXPECT_NEAR(value(t, {-3.0, 0.0}), -5.0, 1e-6) << "left model extrapolates";
  EXPECT_NEAR(value(t, {3.0, 0.0}), -2.0, 1e-6) << "right model extrapolates";
}

TEST(M5Tree, FitsPiecewiseLinearFunction) {
  tx::Object t = make("{}", 2);
  train(t, piecewise_data());
  check_piecewise_fit(t);
}

TEST(M5Tree, FitsPiecewiseLinearFunctionIncrementally) {
  tx::Object t = make("{}", 2);
  train_one_by_one(t, piecewise_data());
  check_piecewise_fit(t);
}

TEST(M5Tree, FitsPiecewiseLinearFunctionWithAllInputModels) {
  tx::Object t = make("{model_inputs: all}", 2);
  train(t, piecewise_data());
  check_piecewise_fit(t);
}

// y = 3 x0 - 2 x1 + 1 + noise, x2 irrelevant.
Data noisy_linear_data(double sigma) {
  Data d;
  d.n = 3;
  tx::Rng rng(8);
  for (int i = 0; i < 400; ++i) {
    std::vector<double> x = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    d.add(x, 3 * x[0] - 2 * x[1] + 1 + sigma * rng.normal());
  }
  return d;
}

// Ordinary least squares with an intercept, fitted here independently.
Eigen::VectorXd ols(const Data& d) {
  Eigen::MatrixXd a(d.size(), d.n + 1);
  Eigen::VectorXd b(d.size());
  for (uint32_t i = 0; i < d.size(); ++i) {
    a(i, 0) = 1;
    for (uint32_t j = 0; j < d.n; ++j) a(i, j + 1) = d.x[i * d.n + j];
    b(i) = d.y[i];
  }
  return a.colPivHouseholderQr().solve(b);
}

// Pruning (§4.1.1) collapses a linear function to a single linear model:
// the tree then answers exactly as one least-squares fit on all the data.
TEST(M5Tree, PruningCollapsesLinearFunctionToOneModel) {
  const Data d = noisy_linear_data(0.05);
  const Eigen::VectorXd w = ols(d);
  tx::Object pruned = make("{model_inputs: all}", 3), grown = make("{model_inputs: all, prune: false}", 3);
  train(pruned, d);
  train(grown, d);
  double max_grown_gap = 0;
  tx::Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const std::vector<double> x = {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
    const double expect = w(0) + w(1) * x[0] + w(2) * x[1] + w(3) * x[2];
    EXPECT_NEAR(value(pruned, x), expect, 1e-6);
    max_grown_gap = std::max(max_grown_gap, std::fabs(value(grown, x) - expect));
  }
  EXPECT_GT(max_grown_gap, 1e-3) << "without pruning the tree should not be one model";
}

// prune_error: training prunes where a node's model fits its training data
// at least as well as its subtree (the book's §4.1.1 wording), so the tree
// it keeps has the lowest training error of all prunings of the grown tree:
// no more than Quinlan's estimated-error pruning's, nor the grown tree's.
// A noise-free linear function still collapses to one exact model.
TEST(M5Tree, TrainingErrorPruningKeepsTheBestFitOfAllPrunings) {
  const Data d = noisy_linear_data(0.05);
  tx::Object training = make("{model_inputs: all, prune_error: training}", 3),
             estimated = make("{model_inputs: all}", 3), grown = make("{model_inputs: all, prune: false}", 3);
  for (const tx::Object* t : {&training, &estimated, &grown}) train(*t, d);
  auto training_mae = [&](const tx::Object& t) {
    double e = 0;
    for (uint32_t i = 0; i < d.size(); ++i)
      e += std::fabs(value(t, std::vector<double>(d.x.begin() + i * d.n, d.x.begin() + (i + 1) * d.n)) - d.y[i]);
    return e / d.size();
  };
  const double e_training = training_mae(training), e_estimated = training_mae(estimated), e_grown = training_mae(grown);
  EXPECT_LT(e_training, e_estimated) << "the estimate prunes the noisy tree to one model; the training error does not";
  EXPECT_LE(e_training, e_grown + 1e-6);  // fits within 1e-7 of the range count as exact
  const Data exact = noisy_linear_data(0.0);
  tx::Object t = make("{prune_error: training}", 3);
  train(t, exact);
  const Eigen::VectorXd w = ols(exact);
  tx::Rng rng(2);
  for (int i = 0; i < 100; ++i) {
    const std::vector<double> x = {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
    EXPECT_NEAR(value(t, x), w(0) + w(1) * x[0] + w(2) * x[1] + w(3) * x[2], 1e-6);
  }
  tx::Object bad = make("{}", 3);
  texplore::CreateRequest req;
  req.params_yaml = "{prune_error: validation}";
  req.inputs.push_back({"x0", -1, 1, false});
  EXPECT_THROW(runtime().create(TX_KIND_LEARNER, "m5_tree", req), tx::Error);
}

TEST(M5Tree, NoiseFreeLinearFunctionIsExactEverywhere) {
  const Data d = noisy_linear_data(0.0);
  tx::Object t = make("{}", 3);
  train(t, d);
  for (double a : {-5.0, -1.0, 0.0, 0.7, 4.0})
    for (double b : {-3.0, 0.2, 1.0, 6.0})
      EXPECT_NEAR(value(t, {a, b, 0.5}), 3 * a - 2 * b + 1, 1e-6) << a << ", " << b;
}

// Incremental updates (§4.1) give the batch tree: fits run over the
// examples in a canonical order, so the answers are bit-identical.
void incremental_equals_batch(const std::string& yaml) {
  tx::Rng rng(13);
  Data d;
  d.n = 3;
  for (int i = 0; i < 300; ++i) {
    std::vector<double> x = {rng.uniform(-1, 1), static_cast<double>(rng.uniform_int(0, 3)),
                             rng.uniform(-1, 1)};
    const double y = (x[1] == 2 ? 3 * x[0] : -x[0]) + (x[2] > 0.3 ? 1.0 : 0.0) + 0.1 * rng.normal();
    d.add(x, y);
  }
  tx::Object batch = make(yaml, 3, 3), inc = make(yaml, 3, 3), chunks = make(yaml, 3, 3);
  train(batch, d);
  train_one_by_one(inc, d);
  uint32_t at = 0;
  while (at < d.size()) {
    const uint32_t c = std::min<uint32_t>(d.size() - at, static_cast<uint32_t>(rng.uniform_int(1, 30)));
    tx::LearnerRef(chunks).update(d.x.data() + static_cast<size_t>(at) * 3, &d.y[at], c);
    at += c;
  }
  int differing = 0;
  for (double a = -1.2; a <= 1.2; a += 0.1)
    for (double b : {0.0, 1.0, 2.0, 3.0, 2.5})
      for (double c = -1.2; c <= 1.2; c += 0.15) {
        const double vb = value(batch, {a, b, c});
        if (value(inc, {a, b, c}) != vb || value(chunks, {a, b, c}) != vb) ++differing;
      }
  EXPECT_EQ(differing, 0) << yaml;
}

TEST(M5Tree, IncrementalEqualsBatch) { incremental_equals_batch("{}"); }
TEST(M5Tree, IncrementalEqualsBatchWithFeatureDrop) {
  incremental_equals_batch("{feature_drop: 0.4}");
  incremental_equals_batch("{feature_drop: 0.4, model_inputs: all}");
}
TEST(M5Tree, IncrementalEqualsBatchWithoutPruning) {
  incremental_equals_batch("{prune: false, min_examples_to_split: 8}");
  incremental_equals_batch("{prune_error: training}");
  incremental_equals_batch("{prune_error: training, model_inputs: all}");
}

// split_recheck > 0 (lazy, see c45_tree's tests): exact while every node
// holds fewer than 1/g examples; a copy continues like the original; and
// it still learns a piecewise linear target.
// `count` examples of 2 inputs uniform in [-1, 1): y = f(x) + N(0, 0.01^2).
template <class F>
Data noisy_plane_data(uint64_t seed, int count, F f) {
  tx::Rng rng(seed);
  Data d;
  d.n = 2;
  for (int i = 0; i < count; ++i) {
    std::vector<double> x = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    d.add(x, f(x[0], x[1]) + 0.01 * rng.normal());
  }
  return d;
}

TEST(M5Tree, LazyTreeIsExactWhileEveryNodeIsSmall) {
  const Data d = noisy_plane_data(4, 24, [](double a, double b) { return a > 0 ? 2 * b : -b; });
  tx::Object batch = make("{min_examples_to_split: 4}", 2, 3), lazy = make("{split_recheck: 0.04}", 2, 3);
  train(batch, d);
  train_one_by_one(lazy, d);
  for (double a = -1; a <= 1; a += 0.1)
    for (double b = -1; b <= 1; b += 0.25) ASSERT_EQ(value(lazy, {a, b}), value(batch, {a, b})) << a << ", " << b;
}

TEST(M5Tree, LazyTreeCopyContinuesLikeTheOriginalAndLearns) {
  const Data d = noisy_plane_data(9, 3000, [](double a, double b) { return a > 0 ? 3 * b + 1 : -b; });
  tx::Object a = make("{split_recheck: 0.1}", 2, 5), again = make("{split_recheck: 0.1}", 2, 5);
  for (uint32_t i = 0; i < 1200; ++i) tx::LearnerRef(a).update(&d.x[2 * i], &d.y[i], 1);
  tx::Object b = a;
  for (uint32_t i = 1200; i < d.size(); ++i) {
    tx::LearnerRef(a).update(&d.x[2 * i], &d.y[i], 1);
    tx::LearnerRef(b).update(&d.x[2 * i], &d.y[i], 1);
  }
  train_one_by_one(again, d);
  double worst = 0;
  for (double x0 = -0.95; x0 <= 0.95; x0 += 0.1)
    for (double x1 = -0.95; x1 <= 0.95; x1 += 0.1) {
      const double va = value(a, {x0, x1});
      ASSERT_EQ(va, value(b, {x0, x1}));
      ASSERT_EQ(va, value(again, {x0, x1}));
      if (std::fabs(x0) > 0.05) worst = std::max(worst, std::fabs(va - (x0 > 0 ? 3 * x1 + 1 : -x1)));
    }
  EXPECT_LT(worst, 0.1);
}

TEST(M5Tree, SampleIsThePrediction) {
  tx::Object t = make("{}", 2);
  train(t, piecewise_data());
  tx::Rng rng(1);
  const double x[2] = {0.5, 0.0};
  double v = 0;
  ASSERT_TRUE(tx::LearnerRef(t).sample(x, rng, v));
  EXPECT_EQ(v, value(t, {0.5, 0.0}));
}

TEST(M5Tree, FewExamplesStillPredict) {
  tx::Object t = make("{}", 3);
  Data d;
  d.n = 3;
  d.add({0.1, 0.2, 0.3}, 2.0);
  train(t, d);
  EXPECT_NEAR(value(t, {0.1, 0.2, 0.3}), 2.0, 1e-12);
  d.add({0.5, -0.2, 0.0}, 4.0);
  tx::LearnerRef(t).update(&d.x[3], &d.y[1], 1);
  EXPECT_TRUE(std::isfinite(value(t, {0.9, 0.9, 0.9})));
}

}  // namespace

TEXPLORE_LEARNER_CONFORMANCE(M5TreeConformance, "m5_tree", "{}", 3);
TEXPLORE_LEARNER_CONFORMANCE(M5TreeAllInputsConformance, "m5_tree",
                             "{model_inputs: all, feature_drop: 0.3}", 3);
TEXPLORE_LEARNER_CONFORMANCE(M5TreeLazyConformance, "m5_tree", "{split_recheck: 0.1}", 3);
