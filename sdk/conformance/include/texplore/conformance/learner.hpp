// Conformance suite for learner plugins (supervised: input vector -> a
// distribution over one scalar output).
//
//   TEXPLORE_LEARNER_CONFORMANCE(MyTreeConformance, "my_tree", "{}", 3);
//
// trains on integer inputs x0..x{n-1} in [0, 9] and instantiates TESTs
// .UntrainedHasNoPrediction, .LearnsConstant, .LearnsSignal,
// .SameSeedSameSamples, .CopyIsIndependent, .ConcurrentQueries,
// .MemberIndexRefused, .UnknownParameterRefused, .BadParameterValuesRefused,
// .Documented.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace learner {

// How far a prediction's mean may be from the value of a noise-free constant
// (smoothing learners such as a GP are not exact).
constexpr double kMeanTolerance = 0.25;
constexpr uint32_t kExamples = 60;

inline Recipe recipe(const std::string& name, const std::string& yaml, uint32_t n,
                     uint64_t seed = 1) {
  Recipe r;
  r.name = name;
  r.params_yaml = yaml;
  r.seed = seed;
  r.inputs = grid_inputs(n);
  return r;
}

inline tx::Object make(const std::string& name, const std::string& yaml, uint32_t n,
                       uint64_t seed = 1) {
  if (!require_plugin(TX_KIND_LEARNER, name))
    throw tx::Error(TX_ERR_NOT_FOUND, name + " not loaded");
  return create(TX_KIND_LEARNER, recipe(name, yaml, n, seed));
}

// Row-major inputs: x0 cycles through 0..9, the others vary more slowly.
inline std::vector<double> inputs(uint32_t n, uint32_t count = kExamples) {
  std::vector<double> x(static_cast<size_t>(count) * n);
  for (uint32_t i = 0; i < count; ++i)
    for (uint32_t j = 0; j < n; ++j) x[i * n + j] = j == 0 ? i % 10 : (i / 10 + 3 * j) % 10;
  return x;
}

inline std::vector<double> constant_outputs(double c, uint32_t count = kExamples) {
  return std::vector<double>(count, c);
}

inline std::vector<double> x0_outputs(uint32_t n, uint32_t count = kExamples) {
  const auto x = inputs(n, count);
  std::vector<double> y(count);
  for (uint32_t i = 0; i < count; ++i) y[i] = x[i * n];
  return y;
}

inline double mean_of(const std::vector<tx_outcome>& d) {
  double m = 0;
  for (const auto& o : d) m += o.probability * o.value;
  return m;
}

// A distribution: finite values, probabilities in [0, 1] that sum to 1.
inline ::testing::AssertionResult well_formed(const std::vector<tx_outcome>& d) {
  if (d.empty()) return ::testing::AssertionFailure() << "no prediction";
  double sum = 0;
  for (const auto& o : d) {
    if (!std::isfinite(o.value)) return ::testing::AssertionFailure() << "value " << o.value;
    if (!(o.probability >= 0 && o.probability <= 1))
      return ::testing::AssertionFailure() << "probability " << o.probability;
    sum += o.probability;
  }
  if (std::fabs(sum - 1.0) > 1e-6)
    return ::testing::AssertionFailure() << "probabilities sum to " << sum;
  return ::testing::AssertionSuccess();
}

inline void train(const tx::LearnerRef& l, uint32_t n, const std::vector<double>& y) {
  const auto x = inputs(n, static_cast<uint32_t>(y.size()));
  l.update(x.data(), y.data(), static_cast<uint32_t>(y.size()));
}

// Everything the const queries return over the first `count` training inputs.
inline std::vector<double> answers(const tx::LearnerRef& l, uint32_t n, uint32_t count = 20) {
  const auto x = inputs(n, count);
  std::vector<double> out;
  std::vector<tx_outcome> d;
  const uint32_t members = l.members();
  for (uint32_t i = 0; i < count; ++i) {
    const double* in = &x[i * n];
    l.predict(in, d);
    out.push_back(static_cast<double>(d.size()));
    for (const auto& o : d) out.insert(out.end(), {o.value, o.probability});
    for (uint32_t m = 0; m < members && m < 4; ++m) {
      l.predict_member(m, in, d);
      out.push_back(static_cast<double>(d.size()));
      for (const auto& o : d) out.insert(out.end(), {o.value, o.probability});
    }
    tx::Rng rng(1000 + i);
    for (int k = 0; k < 5; ++k) {
      double v = 0;
      const bool ok = l.sample(in, rng, v);
      out.push_back(ok ? v : -12345.678);
    }
  }
  return out;
}

inline void untrained_has_no_prediction(const std::string& name, const std::string& yaml,
                                        uint32_t n) {
  tx::Object o = make(name, yaml, n);
  tx::LearnerRef l(o);
  EXPECT_GE(l.members(), 1u);
  const auto x = inputs(n, 3);
  std::vector<tx_outcome> d;
  l.predict(x.data(), d);
  EXPECT_TRUE(d.empty()) << "an untrained learner must return no outcomes (abi.h), got "
                         << d.size();
  tx::Rng rng(1);
  double v = 0;
  EXPECT_FALSE(l.sample(x.data(), rng, v)) << "an untrained learner sampled " << v;
}

inline void learns_constant(const std::string& name, const std::string& yaml, uint32_t n) {
  tx::Object o = make(name, yaml, n);
  tx::LearnerRef l(o);
  train(l, n, constant_outputs(3.0));
  const auto x = inputs(n, 20);
  std::vector<tx_outcome> d;
  for (uint32_t i = 0; i < 20; ++i) {
    const double* in = &x[i * n];
    l.predict(in, d);
    ASSERT_TRUE(well_formed(d)) << "input " << i;
    EXPECT_NEAR(mean_of(d), 3.0, kMeanTolerance) << "trained on the constant 3, input " << i;
    for (uint32_t m = 0; m < l.members(); ++m) {
      l.predict_member(m, in, d);
      EXPECT_TRUE(well_formed(d)) << "member " << m << ", input " << i;
    }
    tx::Rng rng(7 + i);
    double sum = 0;
    for (int k = 0; k < 50; ++k) {
      double v = 0;
      ASSERT_TRUE(l.sample(in, rng, v)) << "a trained learner has no sample";
      ASSERT_TRUE(std::isfinite(v));
      sum += v;
    }
    EXPECT_NEAR(sum / 50, 3.0, kMeanTolerance) << "mean of 50 samples, input " << i;
  }
}

inline void learns_signal(const std::string& name, const std::string& yaml, uint32_t n) {
  tx::Object o = make(name, yaml, n);
  tx::LearnerRef l(o);
  // y = x0, each input seen several times.
  for (int rep = 0; rep < 3; ++rep) train(l, n, x0_outputs(n));
  const auto x = inputs(n, kExamples);
  double low = 0, high = 0;
  int n_low = 0, n_high = 0;
  std::vector<tx_outcome> d;
  for (uint32_t i = 0; i < kExamples; ++i) {
    const double x0 = x[i * n];
    if (x0 != 0 && x0 != 9) continue;
    l.predict(&x[i * n], d);
    ASSERT_TRUE(well_formed(d)) << "input " << i;
    (x0 == 0 ? low : high) += mean_of(d);
    ++(x0 == 0 ? n_low : n_high);
  }
  ASSERT_GT(n_low, 0);
  ASSERT_GT(n_high, 0);
  EXPECT_GT(high / n_high - low / n_low, 4.5)
      << "trained on y = x0, the mean prediction at x0 = 9 (" << high / n_high
      << ") should exceed the one at x0 = 0 (" << low / n_low << ") by more than half the gap";
}

inline void same_seed_same_samples(const std::string& name, const std::string& yaml, uint32_t n) {
  tx::Object a = make(name, yaml, n, 5), b = make(name, yaml, n, 5);
  for (const tx::Object* o : {&a, &b}) {
    train(tx::LearnerRef(*o), n, x0_outputs(n));
    train(tx::LearnerRef(*o), n, constant_outputs(2.0, 30));
  }
  EXPECT_EQ(answers(tx::LearnerRef(a), n), answers(tx::LearnerRef(b), n))
      << "two learners made with the same seed and trained on the same data answer differently";
  EXPECT_EQ(answers(tx::LearnerRef(a), n), answers(tx::LearnerRef(a), n))
      << "asked twice with the same random streams, a learner answers differently: const "
         "queries must draw only from the tx::Rng they are given";
}

inline void copy_is_independent(const std::string& name, const std::string& yaml, uint32_t n) {
  tx::Object o = make(name, yaml, n, 2);
  tx::LearnerRef l(o);
  train(l, n, x0_outputs(n));
  const auto before = answers(l, n);
  tx::Object c = o;
  EXPECT_EQ(answers(tx::LearnerRef(c), n), before) << "a fresh copy answers unlike its original";
  for (int rep = 0; rep < 3; ++rep) train(tx::LearnerRef(c), n, constant_outputs(7.0));
  EXPECT_EQ(answers(l, n), before) << "training a copy changed its original";
  const auto copy_after = answers(tx::LearnerRef(c), n);
  tx::Object c2 = o;
  train(l, n, constant_outputs(-4.0));
  EXPECT_EQ(answers(tx::LearnerRef(c), n), copy_after) << "training the original changed a copy";
  EXPECT_EQ(answers(tx::LearnerRef(c2), n), before) << "training the original changed a copy";
}

// predict, sample, predict_member and num_members are [const].
inline void concurrent_queries(const std::string& name, const std::string& yaml, uint32_t n) {
  tx::Object o = make(name, yaml, n, 3);
  tx::LearnerRef l(o);
  train(l, n, x0_outputs(n));
  const auto reference = answers(l, n);
  std::vector<std::vector<double>> got(kThreads);
  run_concurrently([&](int t) {
    for (int rep = 0; rep < 3; ++rep) got[t] = answers(l, n);
  });
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(got[t], reference) << "thread " << t << " got other answers than a single thread";
}

inline void member_index_refused(const std::string& name, const std::string& yaml, uint32_t n) {
  tx::Object o = make(name, yaml, n);
  tx::LearnerRef l(o);
  train(l, n, constant_outputs(1.0));
  const auto x = inputs(n, 1);
  std::vector<tx_outcome> d;
  const uint32_t m = l.members();
  expect_refused([&] { l.predict_member(m, x.data(), d); }, TX_OK, "member",
                 "predict_member(" + std::to_string(m) + ") of " + std::to_string(m) + " members");
}

}  // namespace learner
}  // namespace conformance
}  // namespace texplore

#define TEXPLORE_LEARNER_CONFORMANCE(SUITE, NAME, PARAMS, NUM_INPUTS)                          \
  TEST(SUITE, UntrainedHasNoPrediction) {                                                      \
    ::texplore::conformance::learner::untrained_has_no_prediction(NAME, PARAMS, NUM_INPUTS);   \
  }                                                                                            \
  TEST(SUITE, LearnsConstant) {                                                                \
    ::texplore::conformance::learner::learns_constant(NAME, PARAMS, NUM_INPUTS);               \
  }                                                                                            \
  TEST(SUITE, LearnsSignal) {                                                                  \
    ::texplore::conformance::learner::learns_signal(NAME, PARAMS, NUM_INPUTS);                 \
  }                                                                                            \
  TEST(SUITE, SameSeedSameSamples) {                                                           \
    ::texplore::conformance::learner::same_seed_same_samples(NAME, PARAMS, NUM_INPUTS);        \
  }                                                                                            \
  TEST(SUITE, CopyIsIndependent) {                                                             \
    ::texplore::conformance::learner::copy_is_independent(NAME, PARAMS, NUM_INPUTS);           \
  }                                                                                            \
  TEST(SUITE, ConcurrentQueries) {                                                             \
    ::texplore::conformance::learner::concurrent_queries(NAME, PARAMS, NUM_INPUTS);            \
  }                                                                                            \
  TEST(SUITE, MemberIndexRefused) {                                                            \
    ::texplore::conformance::learner::member_index_refused(NAME, PARAMS, NUM_INPUTS);          \
  }                                                                                            \
  TEST(SUITE, UnknownParameterRefused) {                                                       \
    ::texplore::conformance::check_unknown_key_refused(                                        \
        TX_KIND_LEARNER, ::texplore::conformance::learner::recipe(NAME, PARAMS, NUM_INPUTS));  \
  }                                                                                            \
  TEST(SUITE, BadParameterValuesRefused) {                                                     \
    ::texplore::conformance::check_bad_values_refused(                                         \
        TX_KIND_LEARNER, ::texplore::conformance::learner::recipe(NAME, PARAMS, NUM_INPUTS));  \
  }                                                                                            \
  TEST(SUITE, Documented) { ::texplore::conformance::check_documented(TX_KIND_LEARNER, NAME); } \
  static_assert(true, "")
