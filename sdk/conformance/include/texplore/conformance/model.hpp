// Conformance suite for model plugins (MDP models learnt from experiences).
//
//   TEXPLORE_MODEL_CONFORMANCE(MyModelConformance, "my_model", "{}",
//                              "two_rooms", "{}", /*history_length=*/0);
//
// trains the model on random-action experience from the named environment
// and instantiates TESTs .SensiblePredictions, .StatsWellFormed,
// .DistributionWellFormed, .SameSeedSameSamples, .CopyIsIndependent,
// .ConcurrentQueries, .OutOfRangeActionRefused, .LongHistoryRefused,
// .ShortHistoryAccepted, .UnknownParameterRefused, .BadParameterValuesRefused,
// .Documented.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace model {

constexpr uint32_t kSteps = 300;

struct World {
  EnvHandle env;
  std::vector<tx::Experience> data;     // random-action experience
  std::vector<tx::Experience> queries;  // distinct (s, h, a) of `data`
  uint32_t k = 0;
};

inline World world(const std::string& env_name, const std::string& env_yaml, uint32_t k) {
  if (!require_plugin(TX_KIND_ENV, env_name))
    throw tx::Error(TX_ERR_NOT_FOUND, env_name + " not loaded");
  World w;
  w.env = EnvHandle::make(env_name, env_yaml, 3);
  w.k = k;
  w.data = collect_experiences(w.env, k, kSteps, 31);
  std::map<std::vector<double>, bool> seen;
  for (const auto& x : w.data) {
    std::vector<double> key = x.state;
    for (uint32_t h : x.history) key.push_back(h);
    key.push_back(x.action);
    if (seen.emplace(key, true).second && w.queries.size() < 40) w.queries.push_back(x);
  }
  return w;
}

inline Recipe recipe(const std::string& name, const std::string& yaml, const World& w,
                     uint64_t seed = 1) {
  Recipe r;
  r.name = name;
  r.params_yaml = yaml;
  r.seed = seed;
  r.env = w.env.spec_c;
  r.history_length = w.k;
  return r;
}

inline tx::Object make(const std::string& name, const std::string& yaml, const World& w,
                       uint64_t seed = 1) {
  if (!require_plugin(TX_KIND_MODEL, name)) throw tx::Error(TX_ERR_NOT_FOUND, name + " not loaded");
  return create(TX_KIND_MODEL, recipe(name, yaml, w, seed));
}

// Trains on the experience a few times over, so that models which wait for
// several visits (KWIK-style) know the visited inputs.
inline void train(const tx::ModelRef& m, const std::vector<tx::Experience>& data, int reps = 3) {
  for (int r = 0; r < reps; ++r) m.update(data);
}

// Everything the const queries return over `w.queries`.
inline std::vector<double> answers(const tx::ModelRef& m, const World& w) {
  const uint32_t nf = w.env.spec.num_features();
  std::vector<double> out, next(nf);
  std::vector<double> dist;
  for (size_t q = 0; q < w.queries.size(); ++q) {
    const tx::Experience& x = w.queries[q];
    tx::Rng rng(500 + q);
    for (int i = 0; i < 4; ++i) {
      double r = 0;
      bool term = false;
      const bool known = m.sample(x.state.data(), x.history.data(),
                                  static_cast<uint32_t>(x.history.size()), x.action, rng,
                                  next.data(), r, term);
      out.push_back(known);
      if (known) {
        out.insert(out.end(), next.begin(), next.end());
        out.push_back(r);
        out.push_back(term);
      }
    }
    const tx::ModelStats s = m.stats(x.state.data(), x.history.data(),
                                     static_cast<uint32_t>(x.history.size()), x.action);
    out.insert(out.end(), {static_cast<double>(s.members), s.variance, s.disagreement, s.novelty,
                           s.visits});
    uint32_t count = 0;
    if (m.distribution(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()),
                       x.action, nf, dist, count)) {
      out.push_back(count);
      out.insert(out.end(), dist.begin(), dist.begin() + static_cast<long>(count) * (nf + 3));
    }
  }
  return out;
}

inline void sensible_predictions(const std::string& name, const std::string& yaml,
                                 const std::string& env_name, const std::string& env_yaml,
                                 uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  const tx::EnvSpec& s = w.env.spec;
  const uint32_t nf = s.num_features();
  tx::Object o = make(name, yaml, w);
  tx::ModelRef m(o);
  std::vector<double> next(nf);
  {  // An untrained model may or may not predict, but must answer.
    const tx::Experience& x = w.queries.front();
    tx::Rng rng(1);
    double r = 0;
    bool term = false;
    const bool known = m.sample(x.state.data(), x.history.data(),
                                static_cast<uint32_t>(x.history.size()), x.action, rng,
                                next.data(), r, term);
    if (known) {
      EXPECT_TRUE(finite_all(next.data(), nf) && std::isfinite(r));
    }
  }
  // Seed experiences arrive through update() too.
  tx::EnvRef e(w.env.object);
  const auto seeds = e.seed_experiences(nf);
  if (!seeds.empty()) m.update(seeds);
  train(m, w.data);
  bool any_terminal = false;
  for (const auto& x : w.data) any_terminal = any_terminal || x.terminal;
  for (const auto& x : seeds) any_terminal = any_terminal || x.terminal;
  const double rspan = std::max(1.0, s.reward_max - s.reward_min);
  size_t known_count = 0;
  for (size_t q = 0; q < w.queries.size(); ++q) {
    const tx::Experience& x = w.queries[q];
    tx::Rng rng(40 + q);
    double r = 0;
    bool term = false;
    std::fill(next.begin(), next.end(), std::numeric_limits<double>::quiet_NaN());
    if (!m.sample(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()),
                  x.action, rng, next.data(), r, term))
      continue;
    ++known_count;
    for (uint32_t i = 0; i < nf; ++i) {
      const tx::Feature& f = s.features[i];
      const double span = std::max(1.0, f.max - f.min);
      EXPECT_TRUE(std::isfinite(next[i]) && next[i] >= f.min - span && next[i] <= f.max + span)
          << "query " << q << ": predicted " << f.name << " = " << next[i]
          << " is far outside the feature's range [" << f.min << ", " << f.max << "]";
    }
    EXPECT_TRUE(std::isfinite(r) && r >= s.reward_min - rspan && r <= s.reward_max + rspan)
        << "query " << q << ": predicted reward " << r << " is far outside ["
        << s.reward_min << ", " << s.reward_max << "]";
    if (!any_terminal) {
      EXPECT_FALSE(term) << "query " << q << ": predicts a terminal state, but no experience "
                            "it was trained on was terminal";
    }
  }
  EXPECT_GE(known_count * 2, w.queries.size())
      << "after training on each input 3 times or more, the model predicts only " << known_count
      << " of " << w.queries.size() << " of them";
}

inline void stats_well_formed(const std::string& name, const std::string& yaml,
                              const std::string& env_name, const std::string& env_yaml,
                              uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  tx::Object o = make(name, yaml, w);
  tx::ModelRef m(o);
  for (int phase = 0; phase < 2; ++phase) {
    if (phase == 1) train(m, w.data);
    for (const auto& x : w.queries) {
      const tx::ModelStats st =
          m.stats(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action);
      EXPECT_GE(st.members, 1u);
      for (double v : {st.variance, st.disagreement, st.novelty, st.visits})
        EXPECT_TRUE(std::isfinite(v) && v >= 0) << (phase ? "trained" : "untrained")
                                                << ": statistic " << v << " not finite and >= 0";
    }
  }
}

inline void distribution_well_formed(const std::string& name, const std::string& yaml,
                                     const std::string& env_name, const std::string& env_yaml,
                                     uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  const uint32_t nf = w.env.spec.num_features();
  tx::Object o = make(name, yaml, w);
  tx::ModelRef m(o);
  train(m, w.data);
  std::vector<double> d;
  for (size_t q = 0; q < w.queries.size(); ++q) {
    const tx::Experience& x = w.queries[q];
    uint32_t count = 0;
    if (!m.distribution(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()),
                        x.action, nf, d, count)) {
      if (q == 0) GTEST_SKIP() << name << " offers no distribution (optional)";
      ADD_FAILURE() << "distribution offered for some queries only (query " << q << ")";
      continue;
    }
    double sum = 0;
    for (uint32_t i = 0; i < count; ++i) {
      const double* row = &d[static_cast<size_t>(i) * (nf + 3)];
      EXPECT_TRUE(row[0] >= 0 && row[0] <= 1) << "query " << q << ": probability " << row[0];
      EXPECT_TRUE(std::isfinite(row[1])) << "query " << q << ": reward " << row[1];
      EXPECT_TRUE(row[2] == 0 || row[2] == 1) << "query " << q << ": terminal " << row[2];
      EXPECT_TRUE(finite_all(row + 3, nf)) << "query " << q;
      sum += row[0];
    }
    if (count > 0) {
      EXPECT_NEAR(sum, 1.0, 1e-6) << "query " << q << ": probabilities do not sum to 1";
    }
  }
}

inline void same_seed_same_samples(const std::string& name, const std::string& yaml,
                                   const std::string& env_name, const std::string& env_yaml,
                                   uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  tx::Object a = make(name, yaml, w, 9), b = make(name, yaml, w, 9);
  train(tx::ModelRef(a), w.data);
  train(tx::ModelRef(b), w.data);
  EXPECT_EQ(answers(tx::ModelRef(a), w), answers(tx::ModelRef(b), w))
      << "two models made with the same seed and trained on the same experiences answer "
         "differently under the same random streams";
  EXPECT_EQ(answers(tx::ModelRef(a), w), answers(tx::ModelRef(a), w))
      << "asked twice with the same random streams, a model answers differently: const "
         "queries must draw only from the tx::Rng they are given";
}

// Experience that contradicts `data`: every transition loops back with the
// largest reward.
inline std::vector<tx::Experience> contradicting(const World& w) {
  std::vector<tx::Experience> v = w.data;
  for (auto& x : v) {
    x.next_state = x.state;
    x.reward = w.env.spec.reward_max;
  }
  return v;
}

inline void copy_is_independent(const std::string& name, const std::string& yaml,
                                const std::string& env_name, const std::string& env_yaml,
                                uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  tx::Object o = make(name, yaml, w, 4);
  tx::ModelRef m(o);
  train(m, w.data);
  const auto before = answers(m, w);
  tx::Object c = o;
  EXPECT_EQ(answers(tx::ModelRef(c), w), before) << "a fresh copy answers unlike its original";
  train(tx::ModelRef(c), contradicting(w));
  EXPECT_EQ(answers(m, w), before) << "training a copy changed its original";
  tx::Object c2 = o;
  const auto copy_after = answers(tx::ModelRef(c), w);
  train(m, contradicting(w));
  EXPECT_EQ(answers(tx::ModelRef(c), w), copy_after) << "training the original changed a copy";
  EXPECT_EQ(answers(tx::ModelRef(c2), w), before) << "training the original changed a copy";
}

// sample, stats and distribution are [const].
inline void concurrent_queries(const std::string& name, const std::string& yaml,
                               const std::string& env_name, const std::string& env_yaml,
                               uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  tx::Object o = make(name, yaml, w, 6);
  tx::ModelRef m(o);
  train(m, w.data);
  const auto reference = answers(m, w);
  std::vector<std::vector<double>> got(kThreads);
  run_concurrently([&](int t) {
    for (int rep = 0; rep < 3; ++rep) got[t] = answers(m, w);
  });
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(got[t], reference) << "thread " << t << " got other answers than a single thread";
}

inline void out_of_range_action_refused(const std::string& name, const std::string& yaml,
                                        const std::string& env_name, const std::string& env_yaml,
                                        uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  const uint32_t nf = w.env.spec.num_features();
  const uint32_t na = w.env.spec.num_actions();
  tx::Object o = make(name, yaml, w);
  tx::ModelRef m(o);
  train(m, w.data, 1);
  const auto before = answers(m, w);
  const tx::Experience& x = w.queries.front();
  const uint32_t hl = static_cast<uint32_t>(x.history.size());
  std::vector<double> next(nf);
  for (uint32_t bad : {na, 0xFFFFFFFFu}) {
    const std::string what = " with action " + std::to_string(bad) + " of " + std::to_string(na);
    expect_refused(
        [&] {
          tx::Rng rng(1);
          double r = 0;
          bool term = false;
          m.sample(x.state.data(), x.history.data(), hl, bad, rng, next.data(), r, term);
        },
        TX_ERR_INVALID_ARGUMENT, "action", "sample" + what);
    expect_refused([&] { m.stats(x.state.data(), x.history.data(), hl, bad); },
                   TX_ERR_INVALID_ARGUMENT, "action", "stats" + what);
    std::vector<tx::Experience> batch(w.data.begin(), w.data.begin() + 3);
    batch.back().action = bad;
    expect_refused([&] { m.update(batch); }, TX_ERR_INVALID_ARGUMENT, "action",
                   "update with an experience" + what);
  }
  EXPECT_EQ(answers(m, w), before) << "a refused call changed the model";
}

inline void long_history_refused(const std::string& name, const std::string& yaml,
                                 const std::string& env_name, const std::string& env_yaml,
                                 uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  const uint32_t nf = w.env.spec.num_features();
  tx::Object o = make(name, yaml, w);
  tx::ModelRef m(o);
  train(m, w.data, 1);
  const tx::Experience& x = w.queries.front();
  std::vector<uint32_t> h(k + 1, 0);
  std::vector<double> next(nf);
  expect_refused(
      [&] {
        tx::Rng rng(1);
        double r = 0;
        bool term = false;
        m.sample(x.state.data(), h.data(), k + 1, 0, rng, next.data(), r, term);
      },
      TX_ERR_INVALID_ARGUMENT, "history",
      "sample with a history of " + std::to_string(k + 1) + " actions (k = " + std::to_string(k) + ")");
  expect_refused([&] { m.stats(x.state.data(), h.data(), k + 1, 0); }, TX_ERR_INVALID_ARGUMENT,
                 "history", "stats with a history longer than k");
}

// abi.h allows history_length < k (e.g. at the start of an episode).
inline void short_history_accepted(const std::string& name, const std::string& yaml,
                                   const std::string& env_name, const std::string& env_yaml,
                                   uint32_t k) {
  if (k == 0) GTEST_SKIP() << "k = 0";
  const World w = world(env_name, env_yaml, k);
  const uint32_t nf = w.env.spec.num_features();
  tx::Object o = make(name, yaml, w);
  tx::ModelRef m(o);
  train(m, w.data);
  std::vector<double> next(nf);
  for (const auto& x : w.queries) {
    for (uint32_t hl = 0; hl < k; ++hl) {
      tx::Rng rng(hl);
      double r = 0;
      bool term = false;
      if (m.sample(x.state.data(), x.history.data(), hl, x.action, rng, next.data(), r, term)) {
        EXPECT_TRUE(finite_all(next.data(), nf) && std::isfinite(r));
      }
      const tx::ModelStats st = m.stats(x.state.data(), x.history.data(), hl, x.action);
      EXPECT_GE(st.members, 1u);
    }
  }
}

// A model is created for an environment's spec, so the parameter checks need
// one too.
inline void unknown_key_refused(const std::string& name, const std::string& yaml,
                                const std::string& env_name, const std::string& env_yaml,
                                uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  check_unknown_key_refused(TX_KIND_MODEL, recipe(name, yaml, w));
}

inline void bad_values_refused(const std::string& name, const std::string& yaml,
                               const std::string& env_name, const std::string& env_yaml,
                               uint32_t k) {
  const World w = world(env_name, env_yaml, k);
  check_bad_values_refused(TX_KIND_MODEL, recipe(name, yaml, w));
}

}  // namespace model
}  // namespace conformance
}  // namespace texplore

#define TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, TESTNAME, FN, NAME, PARAMS, ENV, ENV_PARAMS, K) \
  TEST(SUITE, TESTNAME) { ::texplore::conformance::model::FN(NAME, PARAMS, ENV, ENV_PARAMS, K); }

#define TEXPLORE_MODEL_CONFORMANCE(SUITE, NAME, PARAMS, ENV, ENV_PARAMS, K)                     \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, SensiblePredictions, sensible_predictions, NAME,     \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, StatsWellFormed, stats_well_formed, NAME, PARAMS,    \
                                   ENV, ENV_PARAMS, K)                                         \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, DistributionWellFormed, distribution_well_formed,    \
                                   NAME, PARAMS, ENV, ENV_PARAMS, K)                           \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, SameSeedSameSamples, same_seed_same_samples, NAME,   \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, CopyIsIndependent, copy_is_independent, NAME,        \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, ConcurrentQueries, concurrent_queries, NAME, PARAMS, \
                                   ENV, ENV_PARAMS, K)                                         \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, OutOfRangeActionRefused,                             \
                                   out_of_range_action_refused, NAME, PARAMS, ENV, ENV_PARAMS, \
                                   K)                                                          \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, LongHistoryRefused, long_history_refused, NAME,      \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, ShortHistoryAccepted, short_history_accepted, NAME,  \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, UnknownParameterRefused, unknown_key_refused, NAME,  \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEXPLORE_MODEL_CONFORMANCE_TEST_(SUITE, BadParameterValuesRefused, bad_values_refused, NAME, \
                                   PARAMS, ENV, ENV_PARAMS, K)                                 \
  TEST(SUITE, Documented) { ::texplore::conformance::check_documented(TX_KIND_MODEL, NAME); }   \
  static_assert(true, "")
