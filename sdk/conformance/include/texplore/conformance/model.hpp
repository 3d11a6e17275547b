// Conformance checks for model plugins (MDP models learnt from experiences).
// They train the model on random-action experience from the subject's
// environment with history length k = Subject::history_length. See
// checks.hpp for the list, gtest.hpp for TEXPLORE_MODEL_CONFORMANCE.
#pragma once

#include <cmath>
#include <limits>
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

inline World world(Report& report, const Subject& s) {
  World w;
  w.env = make_env(report, s.env, s.env_params, 3);
  w.k = s.history_length;
  w.data = collect_experiences(w.env, w.k, s.workload.count(kSteps, 100), 31);
  std::map<std::vector<double>, bool> seen;
  for (const auto& x : w.data) {
    std::vector<double> key = x.state;
    for (uint32_t h : x.history) key.push_back(h);
    key.push_back(x.action);
    if (seen.emplace(key, true).second && w.queries.size() < 40) w.queries.push_back(x);
  }
  TEXPLORE_REQUIRE(report, !w.queries.empty()) << "no experience collected from " << s.env;
  return w;
}

inline tx::Object make(Report& report, const Subject& s, const World& w, uint64_t seed = 1) {
  require_plugin(report, TX_KIND_MODEL, s.name);
  return create(TX_KIND_MODEL, subject_recipe(TX_KIND_MODEL, s, &w.env, seed));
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
      const bool known = m.sample(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()),
                                  x.action, rng, next.data(), r, term);
      out.push_back(known);
      if (known) {
        out.insert(out.end(), next.begin(), next.end());
        out.push_back(r);
        out.push_back(term);
      }
    }
    const tx::ModelStats st =
        m.stats(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action);
    out.insert(out.end(), {static_cast<double>(st.members), st.variance, st.disagreement, st.novelty, st.visits});
    uint32_t count = 0;
    if (m.distribution(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action, nf,
                       dist, count)) {
      out.push_back(count);
      out.insert(out.end(), dist.begin(), dist.begin() + static_cast<long>(count) * (nf + 3));
    }
  }
  return out;
}

inline void sensible_predictions(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  const tx::EnvSpec& s = w.env.spec;
  const uint32_t nf = s.num_features();
  tx::Object o = make(report, subject, w);
  tx::ModelRef m(o);
  std::vector<double> next(nf);
  {  // An untrained model may or may not predict, but must answer.
    const tx::Experience& x = w.queries.front();
    tx::Rng rng(1);
    double r = 0;
    bool term = false;
    const bool known = m.sample(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action,
                                rng, next.data(), r, term);
    TEXPLORE_EXPECT(report, !known || (finite_all(next.data(), nf) && std::isfinite(r)))
        << "an untrained model predicts a non-finite state or reward";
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
    if (!m.sample(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action, rng,
                  next.data(), r, term))
      continue;
    ++known_count;
    for (uint32_t i = 0; i < nf; ++i) {
      const tx::Feature& f = s.features[i];
      const double span = std::max(1.0, f.max - f.min);
      TEXPLORE_EXPECT(report, std::isfinite(next[i]) && next[i] >= f.min - span && next[i] <= f.max + span)
          << "query " << q << ": predicted " << f.name << " = " << next[i] << " is far outside the feature's range ["
          << f.min << ", " << f.max << "]";
    }
    TEXPLORE_EXPECT(report, std::isfinite(r) && r >= s.reward_min - rspan && r <= s.reward_max + rspan)
        << "query " << q << ": predicted reward " << r << " is far outside [" << s.reward_min << ", " << s.reward_max
        << "]";
    TEXPLORE_EXPECT(report, any_terminal || !term)
        << "query " << q << ": predicts a terminal state, but no experience it was trained on was terminal";
  }
  TEXPLORE_EXPECT_CMP(report, known_count * 2, >=, w.queries.size())
      << "after training on each input 3 times or more, the model predicts only " << known_count << " of "
      << w.queries.size() << " of them";
}

inline void stats_well_formed(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  tx::Object o = make(report, subject, w);
  tx::ModelRef m(o);
  for (int phase = 0; phase < 2; ++phase) {
    if (phase == 1) train(m, w.data);
    for (const auto& x : w.queries) {
      const tx::ModelStats st =
          m.stats(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action);
      TEXPLORE_EXPECT_CMP(report, st.members, >=, 1u) << (phase ? "trained" : "untrained");
      for (double v : {st.variance, st.disagreement, st.novelty, st.visits})
        TEXPLORE_EXPECT(report, std::isfinite(v) && v >= 0)
            << (phase ? "trained" : "untrained") << ": statistic " << v << " not finite and >= 0";
    }
  }
}

inline void distribution_well_formed(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  const uint32_t nf = w.env.spec.num_features();
  tx::Object o = make(report, subject, w);
  tx::ModelRef m(o);
  train(m, w.data);
  std::vector<double> d;
  for (size_t q = 0; q < w.queries.size(); ++q) {
    const tx::Experience& x = w.queries[q];
    uint32_t count = 0;
    if (!m.distribution(x.state.data(), x.history.data(), static_cast<uint32_t>(x.history.size()), x.action, nf, d,
                        count)) {
      if (q == 0) TEXPLORE_SKIP(report) << subject.name << " offers no distribution (optional)";
      TEXPLORE_FAIL(report) << "distribution offered for some queries only (query " << q << ")";
      continue;
    }
    double sum = 0;
    for (uint32_t i = 0; i < count; ++i) {
      const double* row = &d[static_cast<size_t>(i) * (nf + 3)];
      TEXPLORE_EXPECT(report, row[0] >= 0 && row[0] <= 1) << "query " << q << ": probability " << row[0];
      TEXPLORE_EXPECT(report, std::isfinite(row[1])) << "query " << q << ": reward " << row[1];
      TEXPLORE_EXPECT(report, row[2] == 0 || row[2] == 1) << "query " << q << ": terminal " << row[2];
      TEXPLORE_EXPECT(report, finite_all(row + 3, nf)) << "query " << q << ": a non-finite next state";
      sum += row[0];
    }
    if (count > 0) {
      TEXPLORE_EXPECT_NEAR(report, sum, 1.0, 1e-6) << "query " << q << ": probabilities do not sum to 1";
    }
  }
}

inline void same_seed_same_samples(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  tx::Object a = make(report, subject, w, 9), b = make(report, subject, w, 9);
  train(tx::ModelRef(a), w.data);
  train(tx::ModelRef(b), w.data);
  TEXPLORE_EXPECT(report, answers(tx::ModelRef(a), w) == answers(tx::ModelRef(b), w))
      << "two models made with the same seed and trained on the same experiences answer differently under the "
         "same random streams";
  TEXPLORE_EXPECT(report, answers(tx::ModelRef(a), w) == answers(tx::ModelRef(a), w))
      << "asked twice with the same random streams, a model answers differently: const queries must draw only "
         "from the tx::Rng they are given";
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

inline void copy_is_independent(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  tx::Object o = make(report, subject, w, 4);
  tx::ModelRef m(o);
  train(m, w.data);
  const auto before = answers(m, w);
  tx::Object c = o;
  TEXPLORE_EXPECT(report, answers(tx::ModelRef(c), w) == before) << "a fresh copy answers unlike its original";
  train(tx::ModelRef(c), contradicting(w));
  TEXPLORE_EXPECT(report, answers(m, w) == before) << "training a copy changed its original";
  tx::Object c2 = o;
  const auto copy_after = answers(tx::ModelRef(c), w);
  train(m, contradicting(w));
  TEXPLORE_EXPECT(report, answers(tx::ModelRef(c), w) == copy_after) << "training the original changed a copy";
  TEXPLORE_EXPECT(report, answers(tx::ModelRef(c2), w) == before) << "training the original changed a copy";
}

// sample, stats and distribution are [const].
inline void concurrent_queries(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  tx::Object o = make(report, subject, w, 6);
  tx::ModelRef m(o);
  train(m, w.data);
  const auto reference = answers(m, w);
  const size_t threads = static_cast<size_t>(subject.workload.threads);
  std::vector<std::vector<double>> got(threads);
  std::vector<std::string> errors(threads);
  run_concurrently(subject.workload.threads, [&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep) got[t] = answers(m, w);
    } catch (const std::exception& e) {
      errors[t] = e.what();
    }
  });
  for (size_t t = 0; t < threads; ++t) {
    TEXPLORE_EXPECT(report, errors[t].empty()) << "thread " << t << ": " << errors[t];
    TEXPLORE_EXPECT(report, got[t] == reference) << "thread " << t << " got other answers than a single thread";
  }
}

inline void out_of_range_action_refused(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  const uint32_t nf = w.env.spec.num_features();
  const uint32_t na = w.env.spec.num_actions();
  tx::Object o = make(report, subject, w);
  tx::ModelRef m(o);
  train(m, w.data, 1);
  const auto before = answers(m, w);
  const tx::Experience& x = w.queries.front();
  const uint32_t hl = static_cast<uint32_t>(x.history.size());
  std::vector<double> next(nf);
  for (uint32_t bad : {na, 0xFFFFFFFFu}) {
    const std::string what = " with action " + std::to_string(bad) + " of " + std::to_string(na);
    expect_refused(
        report,
        [&] {
          tx::Rng rng(1);
          double r = 0;
          bool term = false;
          m.sample(x.state.data(), x.history.data(), hl, bad, rng, next.data(), r, term);
        },
        TX_ERR_INVALID_ARGUMENT, "action", "sample" + what);
    expect_refused(
        report, [&] { m.stats(x.state.data(), x.history.data(), hl, bad); }, TX_ERR_INVALID_ARGUMENT, "action",
        "stats" + what);
    std::vector<tx::Experience> batch(w.data.begin(), w.data.begin() + 3);
    batch.back().action = bad;
    expect_refused(
        report, [&] { m.update(batch); }, TX_ERR_INVALID_ARGUMENT, "action", "update with an experience" + what);
  }
  TEXPLORE_EXPECT(report, answers(m, w) == before) << "a refused call changed the model";
}

inline void long_history_refused(Report& report, const Subject& subject) {
  const World w = world(report, subject);
  const uint32_t k = w.k;
  const uint32_t nf = w.env.spec.num_features();
  tx::Object o = make(report, subject, w);
  tx::ModelRef m(o);
  train(m, w.data, 1);
  const tx::Experience& x = w.queries.front();
  std::vector<uint32_t> h(k + 1, 0);
  std::vector<double> next(nf);
  expect_refused(
      report,
      [&] {
        tx::Rng rng(1);
        double r = 0;
        bool term = false;
        m.sample(x.state.data(), h.data(), k + 1, 0, rng, next.data(), r, term);
      },
      TX_ERR_INVALID_ARGUMENT, "history",
      "sample with a history of " + std::to_string(k + 1) + " actions (k = " + std::to_string(k) + ")");
  expect_refused(
      report, [&] { m.stats(x.state.data(), h.data(), k + 1, 0); }, TX_ERR_INVALID_ARGUMENT, "history",
      "stats with a history longer than k");
}

// abi.h allows history_length < k (e.g. at the start of an episode).
inline void short_history_accepted(Report& report, const Subject& subject) {
  const uint32_t k = subject.history_length;
  if (k == 0) TEXPLORE_SKIP(report) << "k = 0";
  const World w = world(report, subject);
  const uint32_t nf = w.env.spec.num_features();
  tx::Object o = make(report, subject, w);
  tx::ModelRef m(o);
  train(m, w.data);
  std::vector<double> next(nf);
  for (const auto& x : w.queries) {
    for (uint32_t hl = 0; hl < k; ++hl) {
      tx::Rng rng(hl);
      double r = 0;
      bool term = false;
      const bool known = m.sample(x.state.data(), x.history.data(), hl, x.action, rng, next.data(), r, term);
      TEXPLORE_EXPECT(report, !known || (finite_all(next.data(), nf) && std::isfinite(r)))
          << "history of " << hl << " actions: a non-finite prediction";
      const tx::ModelStats st = m.stats(x.state.data(), x.history.data(), hl, x.action);
      TEXPLORE_EXPECT_CMP(report, st.members, >=, 1u) << "history of " << hl << " actions";
    }
  }
}

}  // namespace model
}  // namespace conformance
}  // namespace texplore
