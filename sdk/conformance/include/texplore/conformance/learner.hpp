// Conformance checks for learner plugins (supervised: input vector -> a
// distribution over one scalar output). They train on integer inputs
// x0..x{n-1} in [0, 9], n = Subject::num_inputs. See checks.hpp for the
// list, gtest.hpp for TEXPLORE_LEARNER_CONFORMANCE.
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

inline tx::Object make(Report& report, const Subject& s, uint64_t seed = 1) {
  require_plugin(report, TX_KIND_LEARNER, s.name);
  return create(TX_KIND_LEARNER, subject_recipe(TX_KIND_LEARNER, s, nullptr, seed));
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

// "" when `d` is a distribution (finite values, probabilities in [0, 1]
// that sum to 1), else what is wrong with it.
inline std::string distribution_problem(const std::vector<tx_outcome>& d) {
  if (d.empty()) return "no prediction";
  double sum = 0;
  for (const auto& o : d) {
    if (!std::isfinite(o.value)) return "value " + yaml_number(o.value);
    if (!(o.probability >= 0 && o.probability <= 1)) return "probability " + yaml_number(o.probability);
    sum += o.probability;
  }
  if (std::fabs(sum - 1.0) > 1e-6) return "probabilities sum to " + yaml_number(sum);
  return "";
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

inline void untrained_has_no_prediction(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object o = make(report, s);
  tx::LearnerRef l(o);
  TEXPLORE_EXPECT_CMP(report, l.members(), >=, 1u) << "num_members";
  const auto x = inputs(n, 3);
  std::vector<tx_outcome> d;
  l.predict(x.data(), d);
  TEXPLORE_EXPECT(report, d.empty()) << "an untrained learner must return no outcomes (abi.h), got " << d.size();
  tx::Rng rng(1);
  double v = 0;
  TEXPLORE_EXPECT(report, !l.sample(x.data(), rng, v)) << "an untrained learner sampled " << v;
}

inline void learns_constant(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object o = make(report, s);
  tx::LearnerRef l(o);
  train(l, n, constant_outputs(3.0));
  const auto x = inputs(n, 20);
  std::vector<tx_outcome> d;
  for (uint32_t i = 0; i < 20; ++i) {
    const double* in = &x[i * n];
    l.predict(in, d);
    const std::string problem = distribution_problem(d);
    TEXPLORE_REQUIRE(report, problem.empty()) << "input " << i << ": " << problem;
    TEXPLORE_EXPECT_NEAR(report, mean_of(d), 3.0, kMeanTolerance) << "trained on the constant 3, input " << i;
    for (uint32_t m = 0; m < l.members(); ++m) {
      l.predict_member(m, in, d);
      const std::string member_problem = distribution_problem(d);
      TEXPLORE_EXPECT(report, member_problem.empty()) << "member " << m << ", input " << i << ": " << member_problem;
    }
    tx::Rng rng(7 + i);
    double sum = 0;
    for (int k = 0; k < 50; ++k) {
      double v = 0;
      TEXPLORE_REQUIRE(report, l.sample(in, rng, v)) << "a trained learner has no sample";
      TEXPLORE_REQUIRE(report, std::isfinite(v)) << "sampled " << v;
      sum += v;
    }
    TEXPLORE_EXPECT_NEAR(report, sum / 50, 3.0, kMeanTolerance) << "mean of 50 samples, input " << i;
  }
}

inline void learns_signal(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object o = make(report, s);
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
    const std::string problem = distribution_problem(d);
    TEXPLORE_REQUIRE(report, problem.empty()) << "input " << i << ": " << problem;
    (x0 == 0 ? low : high) += mean_of(d);
    ++(x0 == 0 ? n_low : n_high);
  }
  TEXPLORE_REQUIRE(report, n_low > 0 && n_high > 0) << "no training input with x0 = 0 or 9";
  TEXPLORE_EXPECT_CMP(report, high / n_high - low / n_low, >, 4.5)
      << "trained on y = x0, the mean prediction at x0 = 9 (" << high / n_high << ") should exceed the one at x0 = 0 ("
      << low / n_low << ") by more than half the gap";
}

inline void same_seed_same_samples(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object a = make(report, s, 5), b = make(report, s, 5);
  for (const tx::Object* o : {&a, &b}) {
    train(tx::LearnerRef(*o), n, x0_outputs(n));
    train(tx::LearnerRef(*o), n, constant_outputs(2.0, 30));
  }
  TEXPLORE_EXPECT(report, answers(tx::LearnerRef(a), n) == answers(tx::LearnerRef(b), n))
      << "two learners made with the same seed and trained on the same data answer differently";
  TEXPLORE_EXPECT(report, answers(tx::LearnerRef(a), n) == answers(tx::LearnerRef(a), n))
      << "asked twice with the same random streams, a learner answers differently: const queries must draw only "
         "from the tx::Rng they are given";
}

inline void copy_is_independent(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object o = make(report, s, 2);
  tx::LearnerRef l(o);
  train(l, n, x0_outputs(n));
  const auto before = answers(l, n);
  tx::Object c = o;
  TEXPLORE_EXPECT(report, answers(tx::LearnerRef(c), n) == before) << "a fresh copy answers unlike its original";
  for (int rep = 0; rep < 3; ++rep) train(tx::LearnerRef(c), n, constant_outputs(7.0));
  TEXPLORE_EXPECT(report, answers(l, n) == before) << "training a copy changed its original";
  const auto copy_after = answers(tx::LearnerRef(c), n);
  tx::Object c2 = o;
  train(l, n, constant_outputs(-4.0));
  TEXPLORE_EXPECT(report, answers(tx::LearnerRef(c), n) == copy_after) << "training the original changed a copy";
  TEXPLORE_EXPECT(report, answers(tx::LearnerRef(c2), n) == before) << "training the original changed a copy";
}

// predict, sample, predict_member and num_members are [const].
inline void concurrent_queries(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object o = make(report, s, 3);
  tx::LearnerRef l(o);
  train(l, n, x0_outputs(n));
  const auto reference = answers(l, n);
  const size_t threads = static_cast<size_t>(s.workload.threads);
  std::vector<std::vector<double>> got(threads);
  std::vector<std::string> errors(threads);
  run_concurrently(s.workload.threads, [&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep) got[t] = answers(l, n);
    } catch (const std::exception& e) {
      errors[t] = e.what();
    }
  });
  for (size_t t = 0; t < threads; ++t) {
    TEXPLORE_EXPECT(report, errors[t].empty()) << "thread " << t << ": " << errors[t];
    TEXPLORE_EXPECT(report, got[t] == reference) << "thread " << t << " got other answers than a single thread";
  }
}

inline void member_index_refused(Report& report, const Subject& s) {
  const uint32_t n = s.num_inputs;
  tx::Object o = make(report, s);
  tx::LearnerRef l(o);
  train(l, n, constant_outputs(1.0));
  const auto x = inputs(n, 1);
  std::vector<tx_outcome> d;
  const uint32_t m = l.members();
  expect_refused(
      report, [&] { l.predict_member(m, x.data(), d); }, TX_OK, "member",
      "predict_member(" + std::to_string(m) + ") of " + std::to_string(m) + " members");
}

}  // namespace learner
}  // namespace conformance
}  // namespace texplore
