// Conformance suite for explorer plugins.
//
//   TEXPLORE_EXPLORER_CONFORMANCE(MyExplorerConformance, "my_explorer", "{}",
//                                 "two_rooms", "{}");
//
// creates the explorer for the named environment's spec and instantiates
// TESTs .ChoosesValidActions, .PrefersBetterActions, .PlanningBonusWellFormed,
// .SameSeedSameChoices, .CopyIsIndependent, .ConcurrentQueries,
// .UnknownParameterRefused, .BadParameterValuesRefused, .Documented.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "texplore/conformance/common.hpp"

namespace texplore {
namespace conformance {
namespace explorer {

constexpr int kDraws = 600;

struct World {
  EnvHandle env;
  std::vector<double> state;
};

inline World world(const std::string& env_name, const std::string& env_yaml) {
  if (!require_plugin(TX_KIND_ENV, env_name))
    throw tx::Error(TX_ERR_NOT_FOUND, env_name + " not loaded");
  World w;
  w.env = EnvHandle::make(env_name, env_yaml, 3);
  w.state.resize(w.env.spec.num_features());
  tx::EnvRef(w.env.object).reset(1, w.state.data());
  return w;
}

inline Recipe recipe(const std::string& name, const std::string& yaml, const World& w,
                     uint64_t seed = 1) {
  Recipe r;
  r.name = name;
  r.params_yaml = yaml;
  r.seed = seed;
  r.env = w.env.spec_c;
  return r;
}

inline tx::Object make(const std::string& name, const std::string& yaml, const World& w,
                       uint64_t seed = 1) {
  if (!require_plugin(TX_KIND_EXPLORER, name))
    throw tx::Error(TX_ERR_NOT_FOUND, name + " not loaded");
  return create(TX_KIND_EXPLORER, recipe(name, yaml, w, seed));
}

inline std::vector<double> random_values(uint32_t n, tx::Rng& rng) {
  std::vector<double> v(n);
  for (auto& x : v) x = rng.normal(0.0, 5.0);
  return v;
}

inline std::vector<tx::ModelStats> stats_samples() {
  std::vector<tx::ModelStats> v;
  v.push_back({});
  v.push_back({1, 0.0, 0.0, 0.0, 100.0});
  v.push_back({5, 2.5, 0.3, 0.1, 3.0});
  v.push_back({10, 40.0, 1.5, 1.0, 0.0});
  return v;
}

// Everything the const queries return, under fixed random streams.
inline std::vector<double> answers(const tx::ExplorerRef& e, const World& w) {
  const uint32_t na = w.env.spec.num_actions();
  std::vector<double> out;
  tx::Rng values_rng(3);
  for (int i = 0; i < 40; ++i) {
    const auto v = random_values(na, values_rng);
    tx::Rng rng(200 + static_cast<uint64_t>(i));
    for (int k = 0; k < 3; ++k) out.push_back(e.choose(w.state.data(), v.data(), na, rng));
  }
  for (const auto& s : stats_samples()) out.push_back(e.planning_bonus(s));
  return out;
}

inline void chooses_valid_actions(const std::string& name, const std::string& yaml,
                                  const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  const uint32_t na = w.env.spec.num_actions();
  tx::Object o = make(name, yaml, w);
  tx::ExplorerRef e(o);
  tx::Rng rng(9), values_rng(10);
  const std::vector<double> equal(na, 1.5);
  std::vector<int> counts(na, 0);
  for (int i = 0; i < kDraws; ++i) {
    const auto v = random_values(na, values_rng);
    const uint32_t a = e.choose(w.state.data(), v.data(), na, rng);
    ASSERT_LT(a, na) << "chose action " << a << " of " << na;
    const uint32_t b = e.choose(w.state.data(), equal.data(), na, rng);
    ASSERT_LT(b, na) << "chose action " << b << " of " << na << " (all values equal)";
    ++counts[b];
  }
  // The book breaks ties uniformly at random (tx::argmax_random_tie).
  for (uint32_t a = 0; a < na; ++a)
    EXPECT_GT(counts[a], 0) << "with all values equal, action " << a << " was never chosen in "
                            << kDraws << " draws: ties must be broken at random";
}

// Whatever else it does, an explorer must not avoid the best action: it picks
// it at least 80% as often as a uniformly random choice would.
inline void prefers_better_actions(const std::string& name, const std::string& yaml,
                                   const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  const uint32_t na = w.env.spec.num_actions();
  tx::Object o = make(name, yaml, w);
  tx::ExplorerRef e(o);
  tx::Rng rng(11);
  for (uint32_t best = 0; best < na && best < 4; ++best) {
    std::vector<double> v(na, 0.0);
    v[best] = 100.0;
    int hits = 0;
    for (int i = 0; i < kDraws; ++i) hits += e.choose(w.state.data(), v.data(), na, rng) == best;
    EXPECT_GE(hits, 0.8 * kDraws / na)
        << "the best action " << best << " (value 100, others 0) was chosen " << hits << " of "
        << kDraws << " times";
  }
}

inline void planning_bonus_well_formed(const std::string& name, const std::string& yaml,
                                       const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  tx::Object o = make(name, yaml, w);
  tx::ExplorerRef e(o);
  if (!e.has_bonus()) GTEST_SKIP() << name << " adds no planning bonus (optional)";
  for (const auto& s : stats_samples()) {
    const double b = e.planning_bonus(s);
    EXPECT_TRUE(std::isfinite(b)) << "bonus " << b;
    EXPECT_EQ(b, e.planning_bonus(s)) << "planning_bonus is not a function of its statistics";
  }
}

inline void same_seed_same_choices(const std::string& name, const std::string& yaml,
                                   const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  tx::Object a = make(name, yaml, w, 7), b = make(name, yaml, w, 7);
  EXPECT_EQ(answers(tx::ExplorerRef(a), w), answers(tx::ExplorerRef(b), w))
      << "two explorers made with the same seed choose differently under the same random streams";
  EXPECT_EQ(answers(tx::ExplorerRef(a), w), answers(tx::ExplorerRef(a), w))
      << "asked twice with the same random streams, an explorer answers differently: const "
         "queries must draw only from the tx::Rng they are given";
}

inline void copy_is_independent(const std::string& name, const std::string& yaml,
                                const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  tx::Object o = make(name, yaml, w, 2);
  tx::ExplorerRef e(o);
  e.episode_end(1.0);
  const auto before = answers(e, w);
  tx::Object c = o;
  EXPECT_EQ(answers(tx::ExplorerRef(c), w), before) << "a fresh copy answers unlike its original";
  for (int i = 0; i < 20; ++i) tx::ExplorerRef(c).episode_end(i % 2 ? 100.0 : -100.0);
  EXPECT_EQ(answers(e, w), before) << "episode feedback to a copy changed its original";
  const auto copy_after = answers(tx::ExplorerRef(c), w);
  for (int i = 0; i < 20; ++i) e.episode_end(i % 3 ? -50.0 : 75.0);
  EXPECT_EQ(answers(tx::ExplorerRef(c), w), copy_after)
      << "episode feedback to the original changed a copy";
}

// choose and planning_bonus are [const].
inline void concurrent_queries(const std::string& name, const std::string& yaml,
                               const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  tx::Object o = make(name, yaml, w, 3);
  tx::ExplorerRef e(o);
  const auto reference = answers(e, w);
  std::vector<std::vector<double>> got(kThreads);
  run_concurrently([&](int t) {
    for (int rep = 0; rep < 3; ++rep) got[t] = answers(e, w);
  });
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(got[t], reference) << "thread " << t << " got other answers than a single thread";
}

inline void unknown_key_refused(const std::string& name, const std::string& yaml,
                                const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  check_unknown_key_refused(TX_KIND_EXPLORER, recipe(name, yaml, w));
}

inline void bad_values_refused(const std::string& name, const std::string& yaml,
                               const std::string& env, const std::string& env_yaml) {
  const World w = world(env, env_yaml);
  check_bad_values_refused(TX_KIND_EXPLORER, recipe(name, yaml, w));
}

}  // namespace explorer
}  // namespace conformance
}  // namespace texplore

#define TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, TESTNAME, FN, NAME, PARAMS, ENV, ENV_PARAMS) \
  TEST(SUITE, TESTNAME) { ::texplore::conformance::explorer::FN(NAME, PARAMS, ENV, ENV_PARAMS); }

#define TEXPLORE_EXPLORER_CONFORMANCE(SUITE, NAME, PARAMS, ENV, ENV_PARAMS)                        \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, ChoosesValidActions, chooses_valid_actions, NAME,     \
                                      PARAMS, ENV, ENV_PARAMS)                                     \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, PrefersBetterActions, prefers_better_actions, NAME,   \
                                      PARAMS, ENV, ENV_PARAMS)                                     \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, PlanningBonusWellFormed, planning_bonus_well_formed,  \
                                      NAME, PARAMS, ENV, ENV_PARAMS)                               \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, SameSeedSameChoices, same_seed_same_choices, NAME,    \
                                      PARAMS, ENV, ENV_PARAMS)                                     \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, CopyIsIndependent, copy_is_independent, NAME, PARAMS, \
                                      ENV, ENV_PARAMS)                                             \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, ConcurrentQueries, concurrent_queries, NAME, PARAMS,  \
                                      ENV, ENV_PARAMS)                                             \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, UnknownParameterRefused, unknown_key_refused, NAME,   \
                                      PARAMS, ENV, ENV_PARAMS)                                     \
  TEXPLORE_EXPLORER_CONFORMANCE_TEST_(SUITE, BadParameterValuesRefused, bad_values_refused, NAME,  \
                                      PARAMS, ENV, ENV_PARAMS)                                     \
  TEST(SUITE, Documented) { ::texplore::conformance::check_documented(TX_KIND_EXPLORER, NAME); }    \
  static_assert(true, "")
