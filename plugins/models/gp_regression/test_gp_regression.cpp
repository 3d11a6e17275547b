// Behaviour of gp_regression through the real ABI: the predictive mean and
// variance of Rasmussen and Williams' Alg. 2.1, the budget's two policies,
// and the marginal-likelihood fit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance.hpp"
#include "texplore/core/runtime.hpp"
#include "texplore/sdk.hpp"

namespace {

texplore::Runtime& runtime() { return texplore::conformance::runtime(); }

tx::Object make(const std::string& yaml, uint64_t seed = 1) {
  texplore::CreateRequest req;
  req.params_yaml = yaml;
  req.seed = seed;
  req.inputs = {{"x", 0, 10, false}};
  return runtime().create(TX_KIND_LEARNER, "gp_regression", req);
}

struct Prediction {
  double mean = 0, variance = 0, mode = 0;
  size_t outcomes = 0;
};

Prediction predict(const tx::Object& o, double x) {
  std::vector<tx_outcome> d;
  tx::LearnerRef(o).predict(&x, d);
  Prediction p;
  p.outcomes = d.size();
  double best = -1;
  for (const auto& e : d) {
    p.mean += e.probability * e.value;
    if (e.probability > best) best = e.probability, p.mode = e.value;
  }
  for (const auto& e : d) p.variance += e.probability * (e.value - p.mean) * (e.value - p.mean);
  return p;
}

void train(const tx::Object& o, const std::vector<double>& x, const std::vector<double>& y) {
  tx::LearnerRef(o).update(x.data(), y.data(), static_cast<uint32_t>(y.size()));
}

// With one training point the posterior is known in closed form:
// mean = k (k0 + sn2)^-1 y, variance = sf2 - k^2 / (sf2 + sn2) + sn2.
TEST(GpRegression, OnePointPosteriorInClosedForm) {
  tx::Object o = make("{length_scales: [0.1], signal_variance: 2, noise_variance: 0.5}");
  EXPECT_EQ(predict(o, 3).outcomes, 0u);  // untrained: no prediction
  train(o, {5}, {4});
  // Outputs are centred on their mean (4), so the mean is 4 everywhere.
  const Prediction at = predict(o, 5), far = predict(o, 10);
  EXPECT_EQ(at.outcomes, 3u);
  EXPECT_NEAR(at.mean, 4, 1e-9);
  EXPECT_NEAR(at.mode, 4, 1e-9);
  EXPECT_NEAR(at.variance, 2 - 4.0 / 2.5 + 0.5, 1e-9);
  const double k = 2 * std::exp(-0.5 * (0.5 / 0.1) * (0.5 / 0.1));
  EXPECT_NEAR(far.variance, 2 - k * k / 2.5 + 0.5, 1e-9);
  EXPECT_GT(far.variance, at.variance);
}

TEST(GpRegression, InterpolatesASmoothFunctionWithShrinkingVariance) {
  tx::Object o = make("{length_scales: [0.15], noise_variance: 0.0001}");
  std::vector<double> x, y;
  for (int i = 0; i <= 20; ++i) {
    x.push_back(i * 0.5);
    y.push_back(std::sin(i * 0.5));
  }
  train(o, x, y);
  for (double q : {1.25, 4.75, 8.25}) EXPECT_NEAR(predict(o, q).mean, std::sin(q), 0.02) << q;
  tx::Object mean_only = make("{length_scales: [0.15], noise_variance: 0.0001, predictive: mean}");
  train(mean_only, x, y);
  EXPECT_EQ(predict(mean_only, 4.75).outcomes, 1u);
  EXPECT_NEAR(predict(mean_only, 4.75).mean, predict(o, 4.75).mean, 1e-12);
}

TEST(GpRegression, BudgetKeepsTheRecentPointsOrAUniformSubset) {
  // y = x on a sweep from 0 to 10; with a budget of 10 points, recent keeps
  // only x in [9, 10), the reservoir a sample of the whole sweep.
  tx::Object recent = make("{budget: 10, keep: recent}");
  tx::Object reservoir = make("{budget: 10, keep: reservoir}", 3);
  for (int i = 0; i < 100; ++i) {  // one at a time, as an agent learns
    const double x = i * 0.1, y = x;
    tx::LearnerRef(recent).update(&x, &y, 1);
    tx::LearnerRef(reservoir).update(&x, &y, 1);
  }
  EXPECT_NEAR(predict(recent, 9.5).mean, 9.5, 0.1);
  EXPECT_GT(std::fabs(predict(recent, 1).mean - 1), 5);  // forgotten: back to the kept points' mean
  EXPECT_LT(std::fabs(predict(reservoir, 1).mean - 1), 1.5);
  EXPECT_LT(std::fabs(predict(reservoir, 5).mean - 5), 1.5);
}

// The fit raises the log marginal likelihood: from a length scale too
// short for sin(2x) (the points barely correlate), it lengthens it and the
// interpolation between the training points becomes close.
TEST(GpRegression, MarginalLikelihoodFitImprovesAPoorStart) {
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) {
    x.push_back(i * 0.25);
    y.push_back(std::sin(2 * i * 0.25));
  }
  tx::Object fixed = make("{length_scales: [0.01]}");
  tx::Object fitted = make("{length_scales: [0.01], fit: true, fit_iterations: 300}");
  train(fixed, x, y);
  train(fitted, x, y);
  double fixed_err = 0, fitted_err = 0;
  for (double q : {1.125, 3.375, 5.625, 7.875}) {
    fixed_err = std::max(fixed_err, std::fabs(predict(fixed, q).mean - std::sin(2 * q)));
    fitted_err = std::max(fitted_err, std::fabs(predict(fitted, q).mean - std::sin(2 * q)));
  }
  EXPECT_GT(fixed_err, 0.15);
  EXPECT_LT(fitted_err, fixed_err / 3) << fitted_err << " fitted, " << fixed_err << " fixed";
}

TEST(GpRegression, RejectsBadParameters) {
  for (const char* bad : {"{length_scales: [0.1, 0.2]}", "{length_scales: [0]}", "{budget: 0}", "{keep: oldest}",
                          "{noise_variance: 0}", "{predictive: median}"}) {
    try {
      make(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const tx::Error&) {
    }
  }
}

}  // namespace

TEXPLORE_LEARNER_CONFORMANCE(GpRegressionConformance, "gp_regression", "{}", 3);
TEXPLORE_LEARNER_CONFORMANCE(GpRegressionFitConformance, "gp_regression", "{fit: true, keep: reservoir, budget: 30}", 3);
